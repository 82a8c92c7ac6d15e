// TelemetryColumns: columns by name, errors naming the file and line, and angle unwrapping.

#include "figures/TelemetryColumns.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "cli/CliTestSupport.hpp"
#include "figures/TelemetryFiles.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

/// A telemetry file (every column) in a folder of its own, without a summary.json.
struct CsvFile {
  fs::path path;
  CsvFile(int rows, const std::function<double(const std::string&, double)>& value) {
    path = fs::temp_directory_path() / ("slungsim-columns-" + std::to_string(::getpid())) /
           "telemetry.csv";
    test::writeTelemetry(path, rows, 100.0, value);
  }
  ~CsvFile() { fs::remove_all(path.parent_path()); }
};

TEST(TelemetryColumns, ReadsTheColumnsAskedForByName) {
  const CsvFile f(2, [](const std::string& c, double t) {
    return c == "alpha" ? (t == 0 ? 0.1 : -0.2) : c == "z" ? 5 + 50 * t : 0.0;
  });
  const auto c = TelemetryColumns::read(f.path.string(), {"z", "alpha"});
  ASSERT_EQ(c.rows(), 2u);
  EXPECT_EQ(c.t(), (std::vector<double>{0.0, 0.01}));
  EXPECT_EQ(c.column("alpha"), (std::vector<double>{0.1, -0.2}));
  EXPECT_EQ(c.maxAbs("alpha"), 0.2);
  EXPECT_EQ(c.maxExcursion("z"), 0.5);
  EXPECT_FALSE(c.has("x"));
}

TEST(TelemetryColumns, AMissingColumnOrABadFieldNamesTheFile) {
  const CsvFile f(2, [](const std::string&, double) { return 0.0; });
  try {
    TelemetryColumns::read(f.path.string(), {"alpha_ddot"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'alpha_ddot' (columns: t, x, y, z, vx,"),
              std::string::npos)
        << e.what();
  }
  // "fast" for the second row's z: the fourth field, at byte 1 + len("0.01,0,0,")
  std::string text = slungsim::testing::readFile(f.path);
  const std::size_t row = text.find("\n0.01,") + 1;
  text.replace(text.find(",", text.find(",", text.find(",", row) + 1) + 1) + 1, 1, "fast");
  std::ofstream(f.path, std::ios::binary) << text;
  try {
    TelemetryColumns::read(f.path.string(), {"z"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(f.path.string() +
                                         ":3:10: column 'z': expected a number, got 'fast'"),
              std::string::npos)
        << e.what();
  }
}

TEST(TelemetryColumns, UnwrappingAWrappedRampGivesTheRampBack) {
  // GIVEN a mass going over the top: angle = 1.3 t for 0 <= t <= 10 (13 rad, two turns),
  // as atan2 reports it, wrapped into (-pi, pi]
  std::vector<double> ramp, wrapped;
  for (int k = 0; k <= 1000; ++k) {
    ramp.push_back(1.3 * 0.01 * k);
    wrapped.push_back(std::atan2(std::sin(ramp.back()), std::cos(ramp.back())));
  }
  // THEN unwrapping restores it (to rounding), and leaves an unwrapped signal alone
  const std::vector<double> u = unwrapAngles(wrapped);
  for (std::size_t k = 0; k < u.size(); ++k) ASSERT_NEAR(u[k], ramp[k], 1e-9) << k;
  EXPECT_EQ(unwrapAngles(ramp), ramp);
  // ... and a backwards turn the same way
  std::vector<double> back;
  for (double w : wrapped) back.push_back(-w);
  const std::vector<double> ub = unwrapAngles(back);
  EXPECT_NEAR(ub.back(), -ramp.back(), 1e-9);
}

}  // namespace
}  // namespace slungsim
