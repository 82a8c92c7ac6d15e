#include "engine/Telemetry.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace slungsim {
namespace {

TEST(Telemetry, HeaderStartsWithTheDocumentedColumns) {
  const std::string csv = Telemetry().csv();
  EXPECT_EQ(csv.rfind("t,x,y,z,vx,vy,vz,roll,pitch,yaw,p,q,r,alpha,alpha_dot,beta,beta_dot,", 0),
            0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), ','),
            static_cast<long>(Telemetry::columns().size() - 1));
}

TEST(Telemetry, NumbersReadBackToTheSameDouble) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-17, 123456.789, 9.81, 1e300}) {
    EXPECT_EQ(std::strtod(formatNumber(v).c_str(), nullptr), v) << formatNumber(v);
  }
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
}

TEST(Telemetry, EveryRowHasOneValuePerColumn) {
  Telemetry t;
  SimSample s;
  s.t_s = 0.25;
  s.vehicles.front().alpha_rad = 0.1;
  s.body.vehicles.front().p_W = {1, 2, 3};
  t.record(s);
  t.record(s);
  std::istringstream in(t.csv());
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','),
              static_cast<long>(Telemetry::columns().size() - 1));
    EXPECT_EQ(line.rfind("0.25,1,2,3,", 0), 0u) << line;
  }
  EXPECT_EQ(rows, 2);
}

TEST(Telemetry, WritesAtomicallyAndLeavesNoTemporaryFile) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("slungsim-telemetry-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  writeFileAtomically((dir / "sub" / "a.txt").string(), "hello\n");
  std::ifstream in(dir / "sub" / "a.txt");
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "hello");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "sub")) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  // A target that cannot be written (a folder of that name) throws and leaves nothing behind.
  std::filesystem::create_directories(dir / "taken");
  EXPECT_THROW(writeFileAtomically((dir / "taken").string(), "x"), std::runtime_error);
  int left = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().string().find(".tmp") != std::string::npos) ++left;
  }
  EXPECT_EQ(left, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace slungsim
