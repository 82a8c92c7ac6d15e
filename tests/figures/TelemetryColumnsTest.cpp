// TelemetryColumns: columns by name, errors naming the file and line, and angle unwrapping.

#include "figures/TelemetryColumns.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace slungsim {
namespace {

namespace fs = std::filesystem;

struct CsvFile {
  fs::path path;
  explicit CsvFile(const std::string& text) {
    path = fs::temp_directory_path() / ("slungsim-columns-" + std::to_string(::getpid()) + ".csv");
    std::ofstream(path) << text;
  }
  ~CsvFile() { fs::remove(path); }
};

TEST(TelemetryColumns, ReadsTheColumnsAskedForByName) {
  const CsvFile f("alpha,t,z\n0.1,0,5\n-0.2,0.01,5.5\n");
  const auto c = TelemetryColumns::read(f.path.string(), {"z", "alpha"});
  ASSERT_EQ(c.rows(), 2u);
  EXPECT_EQ(c.t(), (std::vector<double>{0.0, 0.01}));
  EXPECT_EQ(c.column("alpha"), (std::vector<double>{0.1, -0.2}));
  EXPECT_EQ(c.maxAbs("alpha"), 0.2);
  EXPECT_EQ(c.maxExcursion("z"), 0.5);
  EXPECT_FALSE(c.has("x"));
}

TEST(TelemetryColumns, AMissingColumnOrABadFieldNamesTheFile) {
  const CsvFile f("t,z\n0,5\n0.01,fast\n");
  try {
    TelemetryColumns::read(f.path.string(), {"alpha"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'alpha' (columns: t, z)"), std::string::npos)
        << e.what();
  }
  try {
    TelemetryColumns::read(f.path.string(), {"z"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(f.path.string() + ":3: expected a number, got \"fast\""),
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
