// DragDecayFigure: its data file holds every series and the linear drag estimate by the
// formula; the figure is drawn from it, log-scaled when the rates span decades.

#include "figures/DragDecayFigure.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace slungsim {
namespace {

namespace fs = std::filesystem;

/// The numeric rows of block `index` of a gnuplot data text (blocks split by two blank lines).
std::vector<std::vector<double>> block(const std::string& text, int index) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  int current = 0, blank = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      if (++blank == 2) ++current;
      continue;
    }
    blank = 0;
    if (line[0] == '#' || current != index) continue;
    std::istringstream fields(line);
    std::vector<double> row;
    for (std::string f; fields >> f;) row.push_back(f == "NaN" ? NAN : std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

DragDecayFigure twoSeries() {
  DragDecayFigure f("test", 1.2, 0.1);
  f.addSeries({0.0, 0.0, {0.0, 1e-3, 5e-3}, {0.16, 0.16, 0.17}});
  f.addSeries({10.0, 1.0, {0.0, 1e-3, 5e-3}, {4.5, 4.4, NAN}});
  return f;
}

TEST(DragDecayFigure, TheDataHoldEverySeriesAndTheEstimateIsRhoCdAVOver2m) {
  const std::string text = twoSeries().dataText();
  const auto calm = block(text, 0), windy = block(text, 1);
  ASSERT_EQ(calm.size(), 3u);
  ASSERT_EQ(windy.size(), 3u);
  EXPECT_EQ(calm[1][0], 1e-3);
  EXPECT_EQ(calm[1][1], 0.16);
  EXPECT_EQ(calm[2][2], 0.0) << "no wind: no drag damping";
  for (int i = 0; i < 3; ++i) {
    const double cda = windy[i][0];
    const double estimate = 1.2 * cda * 10.0 / (2.0 * 0.1);  // rho C_d A V / (2 m)
    EXPECT_NEAR(windy[i][2], estimate, 1e-15) << i;
    EXPECT_NEAR(windy[i][3], 4.5 + estimate, 1e-12) << "dashed: drag-free rate + estimate";
  }
  EXPECT_NEAR(windy[2][2], 0.3, 1e-15) << "1.2 * 5e-3 * 10 / 0.2";
  EXPECT_TRUE(std::isnan(windy[2][1])) << "a failed fit stays a gap";
  EXPECT_NE(text.find("# index 1: wind_speed_m_s 10 k_alpha_m_s_rad 1"), std::string::npos);
}

TEST(DragDecayFigure, TheScriptDrawsEachLineAndDashesOnlyWindyOnes) {
  const std::string s = twoSeries().script("f.png", "f.png.tmp", "d.dat");
  EXPECT_NE(s.find("'d.dat' index 0 using 1:2 with linespoints"), std::string::npos) << s;
  EXPECT_NE(s.find("'d.dat' index 1 using 1:2 with linespoints"), std::string::npos);
  EXPECT_EQ(s.find("index 0 using 1:4"), std::string::npos) << "no estimate without wind";
  EXPECT_NE(s.find("'d.dat' index 1 using 1:4 with lines dt 2"), std::string::npos);
  EXPECT_NE(s.find("set logscale y"), std::string::npos) << "0.16 to 4.5: over a decade";
  DragDecayFigure narrow("n", 1.2, 0.1);
  narrow.addSeries({5.0, 0.0, {0.0, 1e-3}, {0.16, 0.19}});
  EXPECT_EQ(narrow.script("f.png", "t", "d").find("logscale"), std::string::npos);
}

TEST(DragDecayFigure, WrittenFromItsDataFileAsAPng) {
  const fs::path dir =
      fs::temp_directory_path() / ("slungsim-dragfig-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const DragDecayFigure f = twoSeries();
  std::ofstream(dir / "d.dat") << f.dataText();
  f.write((dir / "f.png").string(), (dir / "d.dat").string());
  std::ifstream png(dir / "f.png", std::ios::binary);
  std::string head(8, '\0');
  png.read(head.data(), 8);
  EXPECT_EQ(head, "\x89PNG\r\n\x1a\n");
  fs::remove_all(dir);
}

TEST(DragDecayFigure, BadInputIsRejected) {
  EXPECT_THROW(DragDecayFigure("x", 0.0, 0.1), std::invalid_argument);
  DragDecayFigure f("x", 1.2, 0.1);
  EXPECT_THROW(f.addSeries({1.0, 0.0, {0.0, 1e-3}, {0.1}}), std::invalid_argument);
  f.addSeries({1.0, 0.0, {0.0}, {NAN}});
  EXPECT_FALSE(f.hasData());
  EXPECT_THROW(f.write("/tmp/never.png", "/tmp/never.dat"), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
