// The telemetry column table (engine/TelemetrySchema.hpp) is the one definition: the CSV header,
// units and meanings come from it in order, the vehicle block is a function of the vehicle index
// (bare names for one vehicle), the generated link names parse back, and no file of the plots or
// the replay spells a column name except through the compile-time lookup.

#include "engine/TelemetrySchema.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "engine/Telemetry.hpp"

namespace slungsim {
namespace {

TEST(TelemetrySchema, TheTableIsTheCsvHeaderInOrder) {
  const std::vector<TelemetryColumn>& columns = telemetryColumns();
  ASSERT_EQ(columns.size(), kBaseTelemetryColumns.size());
  for (std::size_t i = 0; i < columns.size(); ++i) {
    EXPECT_EQ(columns[i].name, kBaseTelemetryColumns[i].name) << i;
    EXPECT_EQ(columns[i].unit, kBaseTelemetryColumns[i].unit) << i;
    EXPECT_EQ(columns[i].meaning, kBaseTelemetryColumns[i].meaning) << i;
    EXPECT_EQ(columns[i].group, kBaseTelemetryColumns[i].group) << i;
  }
  std::string header;
  appendCsvHeader(header);
  // The pinned files' header (tests/cli/PinnedTelemetryTest.cpp pins their bytes).
  EXPECT_EQ(
      header,
      "t,x,y,z,vx,vy,vz,roll,pitch,yaw,p,q,r,alpha,alpha_dot,beta,beta_dot,hinge_alpha,thrust,"
      "tau_roll,tau_pitch,tau_yaw,f1,f2,f3,f4,x_ref,y_ref,z_ref,vx_ref,vy_ref,vz_ref,mass_x,"
      "mass_y,mass_z,wind_x,wind_y,wind_z,wind_mass_x,wind_mass_y,wind_mass_z,drag_vehicle_x,"
      "drag_vehicle_y,drag_vehicle_z,drag_mass_x,drag_mass_y,drag_mass_z\n");
}

TEST(TelemetrySchema, ThirtySevenOfTheFortySevenColumnsAreTheVehicleBlock) {
  // The count: everything but t, the load's position, the wind at it and its drag.
  int per_vehicle = 0;
  for (const TelemetryColumnSpec& c : kBaseTelemetryColumns) per_vehicle += c.per_vehicle;
  EXPECT_EQ(per_vehicle, 37);
  for (const TelemetryColumnSpec& c : kBaseTelemetryColumns) {
    const bool shared = c.group == TelemetryGroup::Time || c.group == TelemetryGroup::Load ||
                        c.group == TelemetryGroup::WindAtLoad ||
                        c.name.substr(0, 10) == "drag_mass_";
    EXPECT_EQ(c.per_vehicle, !shared) << c.name;
  }
}

TEST(TelemetrySchema, TheVehicleBlockIsAFunctionOfTheVehicleIndex) {
  EXPECT_EQ(vehicleColumnName("x", 0, 1), "x");  // one vehicle: today's bare names
  EXPECT_EQ(vehicleColumnName("x", 0, 3), "vehicle1_x");
  EXPECT_EQ(vehicleColumnName("drag_vehicle_z", 2, 3), "vehicle3_drag_vehicle_z");
  EXPECT_THROW(telemetryColumns(PayloadParams{}, 0), std::invalid_argument);  // no vehicle
  const std::vector<TelemetryColumn> one = telemetryColumns(PayloadParams{}, 1);
  ASSERT_EQ(one.size(), telemetryColumns().size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i].name, telemetryColumns()[i].name);
}

TEST(TelemetrySchema, LinkColumnNamesParseBack) {
  EXPECT_EQ(linkColumnName(3, 1), "link3_y");
  EXPECT_EQ(linkColumnIndex("link3_y"), 3);
  EXPECT_EQ(linkColumnIndex("link12_z"), 12);
  EXPECT_EQ(linkColumnIndex("link03_x"), 0);  // no leading zero
  EXPECT_EQ(linkColumnIndex("link3_w"), 0);
  EXPECT_EQ(linkColumnIndex("link_x"), 0);
  EXPECT_EQ(linkColumnIndex("x"), 0);
  PayloadParams chain;
  chain.kind = PayloadKind::Chain;
  chain.chain.resize(2);
  const std::vector<TelemetryColumn> columns = telemetryColumns(chain);
  ASSERT_EQ(columns.size(), 47u + 6u);
  for (std::size_t i = 47; i < columns.size(); ++i) {
    EXPECT_EQ(linkColumnIndex(columns[i].name), static_cast<int>((i - 47) / 3 + 1));
    EXPECT_EQ(columns[i].group, TelemetryGroup::Links);
    EXPECT_EQ(columns[i].unit, "m");
  }
}

TEST(TelemetrySchema, TheLookupFindsExactlyTheTablesNames) {
  static_assert(telemetryColumnName("pitch") == "pitch");
  static_assert(isTelemetryColumnName("cable_distance"));
  static_assert(!isTelemetryColumnName("pich"));
  EXPECT_EQ(findTelemetryColumn("tau_roll")->unit, "N m");
  EXPECT_EQ(findTelemetryColumn("tension")->group, TelemetryGroup::Cable);
  EXPECT_EQ(findTelemetryColumn("link1_x"), nullptr);  // generated, not in the fixed tables
  std::set<std::string_view> names;
  for (const TelemetryColumnSpec& c : kBaseTelemetryColumns) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
  }
  for (const auto& g : kTelemetryGroupNames)
    EXPECT_EQ(valueNamed(kTelemetryGroupNames, g.name), g.value);
}

/// Lines of `path` that spell a fixed column name as a string literal other than through
/// telemetryColumnName(...) or a file's consteval col(...) wrapper of it. Comments are skipped,
/// and so are the one-letter names (t, x, y, z, p, q, r): as text they are everywhere ("1280" "x"
/// "720"); the compile-time lookup is what guards them.
std::vector<std::string> spelledColumns(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> found;
  const std::regex literal("\"([a-z_0-9]+)\"");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string code = line.substr(0, line.find("//"));
    for (auto it = std::sregex_iterator(code.begin(), code.end(), literal);
         it != std::sregex_iterator(); ++it) {
      const std::string name = (*it)[1].str();
      if (name.size() < 2 || !isTelemetryColumnName(name)) continue;
      const std::string before = code.substr(0, static_cast<std::size_t>(it->position()));
      auto endsWith = [&](const std::string& tail) {
        return before.size() >= tail.size() &&
               before.compare(before.size() - tail.size(), tail.size(), tail) == 0;
      };
      if (!endsWith("col(") && !endsWith("telemetryColumnName(")) {
        found.push_back(path.filename().string() + ":" + std::to_string(n) + ": " + line);
      }
    }
  }
  return found;
}

TEST(TelemetrySchema, PlotsAndReplaySpellNoColumnName) {
  // A misspelt name inside telemetryColumnName() does not compile (the ctest
  // engine.TelemetrySchemaMisspeltNameDoesNotCompile); a bare literal would slip past it, so
  // the readers of the table are scanned for one.
  const std::filesystem::path root = SLUNGSIM_SOURCE_DIR;
  std::vector<std::filesystem::path> files = {root / "engine/TelemetryReader.cpp",
                                              root / "engine/TelemetryRunFiles.cpp"};
  for (const char* dir : {"figures", "render", "render/scenario"}) {
    for (const auto& entry : std::filesystem::directory_iterator(root / dir)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".cpp" || ext == ".hpp") files.push_back(entry.path());
    }
  }
  std::vector<std::string> spelled;
  for (const auto& f : files) {
    for (const std::string& s : spelledColumns(f)) spelled.push_back(s);
  }
  std::ostringstream all;
  for (const std::string& s : spelled) all << s << "\n";
  EXPECT_TRUE(spelled.empty()) << all.str();
  EXPECT_GT(files.size(), 20u);  // the scan saw the folders
}

TEST(PayloadKindNames, OneTableBothWays) {
  for (const auto& k : kPayloadKindNames) {
    EXPECT_EQ(payloadKindNamed(payloadKindName(k.value)), k.value);
  }
  EXPECT_STREQ(payloadKindName(PayloadKind::Chain), "chain");
  EXPECT_EQ(payloadKindNamed("Rod"), std::nullopt);  // names are exact
  EXPECT_EQ(quotedNames(kPayloadKindNames), "\"rod\", \"chain\" or \"cable\"");
  EXPECT_EQ(namesOf(kPayloadKindNames), (std::vector<std::string>{"rod", "chain", "cable"}));
}

TEST(CableReducedMass, IsTheTwoBodyReducedMass) {
  // mu = m M / (m + M) = 1 / (1/m + 1/M): both forms agree to a few ulp (each rounds at most
  // three times, relative error <= 3 * 2^-53 each).
  for (const auto& [m, M] : {std::pair{0.1, 0.6}, std::pair{2.0, 2.0}, std::pair{1e-3, 50.0}}) {
    const double mu = cableReducedMass_kg(m, M);
    EXPECT_NEAR(mu, 1.0 / (1.0 / m + 1.0 / M), 8 * 1.1102230246251565e-16 * mu);
    EXPECT_LT(mu, std::min(m, M));
  }
  EXPECT_DOUBLE_EQ(cableReducedMass_kg(2.0, 2.0), 1.0);
}

}  // namespace
}  // namespace slungsim
