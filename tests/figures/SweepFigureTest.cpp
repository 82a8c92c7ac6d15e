// SweepFigure draws a sweep's metric with gnuplot: one band and one line per hue value with a
// "KEY = value" legend, a heat map with image, a real PNG written atomically, unit labels.

#include "figures/SweepFigure.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "figures/SweepTestData.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

class SweepFigureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("slungsim-sweepfig-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static ResultsTable table() {
    return ResultsTable::fromText(testing::kSweepResultsCsv, "results.csv");
  }
  static SweepPlotSpec spec(std::string hue = "", std::string heatmap = "") {
    SweepPlotSpec s;
    s.x_key = "payload.rod_length_m";
    s.y_metric = "alpha_peak_rad";
    s.hue_key = std::move(hue);
    s.heatmap_key = std::move(heatmap);
    return s;
  }
  static std::string readBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static std::uint32_t bigEndian32(const std::string& b, std::size_t at) {
    return (std::uint32_t(std::uint8_t(b[at])) << 24) |
           (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
  }
  bool leftoverTemporaries() const {
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
    }
    return false;
  }
  fs::path dir_;
};

TEST_F(SweepFigureTest, GivenAHueWhenScriptedThenOneBandAndOneLinePerHueValue) {
  const SweepFigure figure(table(), spec("controller.gains.k_alpha_m_s_rad"));
  const std::string script = figure.script("f.png", "f.png.tmp1");
  EXPECT_EQ(count(script, "with filledcurves fc rgb"), 3u) << "two bands and the key entry\n"
                                                           << script;
  EXPECT_EQ(count(script, "using 1:3:4 with filledcurves"), 2u) << "a band per hue value";
  EXPECT_EQ(count(script, "using 1:2 with linespoints"), 2u);
  EXPECT_NE(script.find("title 'controller.gains.k_alpha_m_s_rad = 0'"), std::string::npos);
  EXPECT_NE(script.find("title 'controller.gains.k_alpha_m_s_rad = 1'"), std::string::npos);
  // the data: x, mean, min, max, count; the first hue's first point is 0.1 -> mean 3 of 1..6
  EXPECT_NE(script.find("$s0 << EOD\n0.10000000000000001 3 1 6 3\n10 6 4 8 2\nEOD"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("set xlabel 'payload.rod_length_m [m]'"), std::string::npos);
  EXPECT_NE(script.find("set ylabel 'alpha_peak_rad [rad]'"), std::string::npos);
  EXPECT_NE(script.find("2 runs left out: 2 not completed"), std::string::npos) << "the note";
  EXPECT_NE(script.find("set output 'f.png.tmp1'"), std::string::npos);
  EXPECT_EQ(figure.note(), "2 runs left out: 2 not completed (diverged 1, rod_limit_hit 1)");
}

TEST_F(SweepFigureTest, GivenAHeatmapKeyWhenScriptedThenAnImageOfTheMeans) {
  const SweepFigure figure(table(), spec("", "controller.gains.k_alpha_m_s_rad"));
  const std::string script = figure.script("f.svg", "f.svg.tmp1");
  EXPECT_NE(script.find("with image"), std::string::npos) << script;
  EXPECT_NE(script.find("$grid << EOD\n0 0 3\n1 0 NaN\n2 0 6\n0 1 0.5\n1 1 0.25\n2 1 NaN\nEOD"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("set ytics ('0' 0, '1' 1)"), std::string::npos) << script;
  EXPECT_NE(script.find("set terminal svg"), std::string::npos);
}

TEST_F(SweepFigureTest, GivenHueAndHeatmapTogetherWhenBuiltThenInvalidArgument) {
  EXPECT_THROW(SweepFigure(table(), spec("wind.gusts.0.amplitude_m_s", "seed")),
               std::invalid_argument);
  SweepPlotSpec same = spec("payload.rod_length_m");
  EXPECT_THROW(SweepFigure(table(), same), std::invalid_argument);
}

TEST_F(SweepFigureTest, GivenASweepWhenWrittenAsPngThenAValidCompletePngAndNoTemporaries) {
  SweepFigure figure(table(), spec("controller.gains.k_alpha_m_s_rad"));
  figure.setSize(800, 500);
  const fs::path png = dir_ / "sweep.png";
  figure.write(png.string());
  const std::string bytes = readBytes(png);
  ASSERT_GT(bytes.size(), 45u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(bigEndian32(bytes, 16), 800u);
  EXPECT_EQ(bigEndian32(bytes, 20), 500u);
  EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND");
  EXPECT_FALSE(leftoverTemporaries());
}

TEST_F(SweepFigureTest, GivenAHeatmapWhenWrittenAsSvgThenTheCellLabelsAreInIt) {
  const SweepFigure figure(table(), spec("", "controller.gains.k_alpha_m_s_rad"));
  const fs::path svg = dir_ / "heat.svg";
  figure.write(svg.string());
  const std::string text = readBytes(svg);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  EXPECT_NE(text.find(">0.25<"), std::string::npos) << "the (0.1 m... 9, 1) cell's mean";
  EXPECT_NE(text.find("no value"), std::string::npos);
}

TEST_F(SweepFigureTest, GivenGnuplotFailsWhenWrittenThenErrorAndNoFigure) {
  SweepFigure figure(table(), spec());
  figure.setGnuplotExecutable("false");
  const fs::path png = dir_ / "sweep.png";
  EXPECT_THROW(figure.write(png.string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(leftoverTemporaries());
}

TEST(SweepFigureLabelTest, GivenUnitSuffixesWhenLabelledThenTheUnitIsNamed) {
  EXPECT_EQ(SweepFigure::axisLabel("payload.rod_length_m"), "payload.rod_length_m [m]");
  EXPECT_EQ(SweepFigure::axisLabel("alpha_settling_time_s"), "alpha_settling_time_s [s]");
  EXPECT_EQ(SweepFigure::axisLabel("max_tilt_rad"), "max_tilt_rad [rad]");
  EXPECT_EQ(SweepFigure::axisLabel("wind_peak_m_s"), "wind_peak_m_s [m/s]");
  EXPECT_EQ(SweepFigure::axisLabel("controller.gains.k_alpha_m_s_rad"),
            "controller.gains.k_alpha_m_s_rad [m/(s·rad)]");
  EXPECT_EQ(SweepFigure::axisLabel("seed"), "seed");
}

}  // namespace
}  // namespace slungsim
