// GnuplotFigure draws real figures with gnuplot: PNG (signature and IHDR size), SVG by
// extension, overlays, atomic output, and clear errors for missing columns or gnuplot.

#include "figures/GnuplotFigure.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "figures/TelemetryFiles.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

class GnuplotFigureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("slungsim-figure-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A tiny synthetic run: a decaying swing, a climb to z_ref = 5 (every telemetry column; the
  /// rest are 0), the columns in reverse order so only a lookup by name finds them; `drop`
  /// leaves one out.
  std::string writeRun(const std::string& name, double amplitude_rad,
                       const std::string& drop = "") {
    const fs::path csv = dir_ / name / "telemetry.csv";
    test::writeTelemetry(
        csv, 201, 20.0,
        [&](const std::string& c, double t) {
          if (c == "alpha") return amplitude_rad * std::exp(-0.3 * t) * std::cos(7.5 * t);
          if (c == "x_ref") return 2.0;
          if (c == "thrust") return 6.9 + 0.1 * std::exp(-t);
          if (c == "z") return 5 * (1 - std::exp(-t));
          if (c == "pitch") return 0.1 * std::exp(-t);
          if (c == "x") return 2 + std::exp(-t);
          if (c == "z_ref") return 5.0;
          return 0.0;
        },
        true, drop);
    return csv.string();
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

TEST_F(GnuplotFigureTest, GivenOneRunWhenWrittenAsPngThenValidPngOfRequestedSize) {
  // GIVEN a synthetic run and a 640x800 figure
  GnuplotFigure figure("test");
  figure.addRun(writeRun("a", 0.3), "run a");
  figure.setSize(640, 800);
  // WHEN it is drawn to a .png
  const fs::path png = dir_ / "fig.png";
  figure.write(png.string());
  // THEN the file carries the PNG signature and an IHDR chunk with that size
  const std::string bytes = readBytes(png);
  ASSERT_GT(bytes.size(), 33u);
  const std::array<unsigned char, 8> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (std::size_t i = 0; i < signature.size(); ++i) {
    EXPECT_EQ(static_cast<unsigned char>(bytes[i]), signature[i]) << "signature byte " << i;
  }
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(bigEndian32(bytes, 16), 640u);
  EXPECT_EQ(bigEndian32(bytes, 20), 800u);
  EXPECT_FALSE(leftoverTemporaries());
}

TEST_F(GnuplotFigureTest, GivenSvgExtensionWhenWrittenThenAnSvgDocumentWithTheLegend) {
  GnuplotFigure figure;
  figure.addRun(writeRun("a", 0.3), "with feedback");
  figure.addRun(writeRun("b", 0.1), "without feedback");
  const fs::path svg = dir_ / "fig.svg";
  figure.write(svg.string());
  const std::string text = readBytes(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("with feedback"), std::string::npos);
  EXPECT_NE(text.find("without feedback"), std::string::npos);
}

/// The rows of datablock `name` in a script, each split into numbers.
std::vector<std::vector<double>> dataBlock(const std::string& script, const std::string& name) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(script.substr(script.find(name + " << EOD\n") + name.size() + 8));
  for (std::string line; std::getline(in, line) && line != "EOD";) {
    std::istringstream fields(line);
    std::vector<double> row;
    for (std::string f; fields >> f;) row.push_back(f == "NaN" ? NAN : std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

TEST_F(GnuplotFigureTest, GivenScrambledColumnsWhenScriptedThenColumnsAreFoundByName) {
  GnuplotFigure figure;
  const std::string csv = writeRun("a", 0.3);
  figure.addRun(csv, "a");
  const std::string script = figure.script("x.png", "x.png.tmp");
  // The data go inline: t, then value and reference per panel (z, x, pitch, alpha, u), each
  // with the 12 significant digits of the script (so 1e-5 is loose)
  const auto rows = dataBlock(script, "$run0");
  ASSERT_EQ(rows.size(), 201u);
  const double t = 0.05 * 40;
  ASSERT_EQ(rows[40].size(), 11u);
  EXPECT_NEAR(rows[40][0], t, 1e-12);
  EXPECT_NEAR(rows[40][1], 5 * (1 - std::exp(-t)), 1e-5) << "z";
  EXPECT_EQ(rows[40][2], 5.0) << "z_ref";
  EXPECT_NEAR(rows[40][3], 2 + std::exp(-t), 1e-5) << "x";
  EXPECT_EQ(rows[40][4], 2.0) << "x_ref";
  EXPECT_NEAR(rows[40][7], 0.3 * std::exp(-0.3 * t) * std::cos(7.5 * t), 1e-5) << "alpha";
  EXPECT_TRUE(std::isnan(rows[40][8])) << "alpha has no reference";
  EXPECT_NE(script.find("$run0 using 1:3 with lines dt 2"), std::string::npos)
      << "reference dashed";
  EXPECT_NE(script.find("pngcairo"), std::string::npos);
}

TEST_F(GnuplotFigureTest, GivenATimeWindowThenOnlyItsSamplesAreDrawn) {
  GnuplotFigure figure;
  figure.addRun(writeRun("a", 0.3), "a");
  figure.setTimeWindow(2.0, 3.0);
  const auto rows = dataBlock(figure.script("x.png", "x.png.tmp"), "$run0");
  ASSERT_EQ(rows.size(), 21u) << "t = 2.00, 2.05, ..., 3.00";
  EXPECT_NEAR(rows.front()[0], 2.0, 1e-12);
  EXPECT_NEAR(rows.back()[0], 3.0, 1e-12);
  GnuplotFigure empty;
  empty.addRun(writeRun("b", 0.3), "b");
  empty.setTimeWindow(20.0, 30.0);
  EXPECT_THROW(empty.script("x.png", "x.png.tmp"), std::invalid_argument) << "no samples there";
  EXPECT_THROW(empty.setTimeWindow(3.0, 2.0), std::invalid_argument);
  EXPECT_THROW(empty.setTimeWindow(NAN, 2.0), std::invalid_argument);
}

TEST_F(GnuplotFigureTest, GivenStopsThenMarkersInEveryPanelAndTheHingeStopWhenTheSwingIsLarge) {
  // GIVEN a large swing (0.6 rad, beyond half the pi/4 stop) with a stop at 4 s and one outside
  GnuplotFigure large;
  large.addRun(writeRun("a", 0.6), "a", {4.0, 50.0});
  const std::string s = large.script("x.png", "x.png.tmp");
  std::size_t markers = 0;
  for (std::size_t at = 0;
       (at = s.find("set arrow from 4, graph 0 to 4, graph 1", at)) != std::string::npos; ++at) {
    ++markers;
  }
  EXPECT_EQ(markers, 5u) << "one marker per panel";
  EXPECT_EQ(s.find("set arrow from 50"), std::string::npos) << "outside the run";
  EXPECT_NE(s.find("0.785398163397 with lines dt 4"), std::string::npos) << s;
  EXPECT_NE(s.find("-0.785398163397 with lines dt 4"), std::string::npos);
  EXPECT_NE(s.find("hinge stop ±π/4"), std::string::npos);
  // ... a small swing (0.1 rad) keeps its own scale: no stop lines
  GnuplotFigure small;
  small.addRun(writeRun("b", 0.1), "b");
  EXPECT_EQ(small.script("x.png", "x.png.tmp").find("with lines dt 4"), std::string::npos);
}

TEST_F(GnuplotFigureTest, GivenMoreRunsThanReadableThenSmallMultiples) {
  GnuplotFigure figure;
  for (int i = 0; i < 7; ++i) {
    const std::string n = std::to_string(i);
    figure.addRun(writeRun(std::string("r").append(n), 0.1 * i), std::string("run ").append(n));
  }
  const std::string s = figure.script("x.png", "x.png.tmp");
  EXPECT_NE(s.find("set multiplot layout 5,2 columnsfirst"), std::string::npos) << s;
  // each column of panels has its own legend: runs 0-3 on the left, 4-6 on the right
  EXPECT_NE(s.find("$run3 using 1:2 with lines"), std::string::npos);
  EXPECT_LT(s.find("title 'run 3'"), s.find("title 'run 4'"));
  const fs::path png = dir_ / "multiples.png";
  figure.write(png.string());
  EXPECT_TRUE(fs::exists(png));
}

TEST_F(GnuplotFigureTest, GivenATitleAndSeveralRunsThenTheKeyIsBelowAndReferencesInOneColour) {
  // GIVEN four runs with a reference and a title (the reproduce baselines figure's shape)
  GnuplotFigure figure("Baselines on the abrupt stop");
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i);
    figure.addRun(writeRun(std::string("b").append(n), 0.1 * (i + 1)),
                  std::string("controller ").append(n));
  }
  const std::string s = figure.script("x.png", "x.png.tmp");
  // THEN the key is set once, below the last panel: gnuplot puts an "outside top" key flush
  // under the multiplot title, where four entries ran into it
  EXPECT_EQ(s.find("set key outside top"), std::string::npos) << s;
  const std::size_t key = s.find("set key outside bottom");
  ASSERT_NE(key, std::string::npos) << s;
  EXPECT_EQ(s.find("set key", key + 1), std::string::npos) << "one key";
  EXPECT_GT(key, s.rfind("set ylabel")) << "on the last panel";
  // which names the dashes once, though the last panel (thrust) has no reference itself
  const std::size_t named = s.find("title 'reference (dashed)'");
  ASSERT_NE(named, std::string::npos) << s;
  EXPECT_GT(named, key);
  EXPECT_EQ(s.find("title 'reference (dashed)'", named + 1), std::string::npos);
  // ... and every dashed reference is drawn in the reference colour, not in its run's colour
  std::size_t at = 0;
  int dashed = 0;
  while ((at = s.find("with lines dt 2", at)) != std::string::npos) {
    EXPECT_EQ(s.compare(s.find("lc rgb '", at) + 8, 7, "#000000"), 0) << s.substr(at, 60);
    ++dashed;
    ++at;
  }
  EXPECT_GE(dashed, 4);
  const fs::path png = dir_ / "baselines.png";
  figure.write(png.string());
  EXPECT_TRUE(fs::exists(png));
}

TEST_F(GnuplotFigureTest, GivenMissingColumnWhenWrittenThenErrorNamesColumnAndNoFile) {
  GnuplotFigure figure;
  figure.addRun(writeRun("a", 0.3, "alpha"), "a");
  const fs::path png = dir_ / "fig.png";
  try {
    figure.write(png.string());
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("missing column 'alpha'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(leftoverTemporaries());
}

TEST_F(GnuplotFigureTest, GivenNoGnuplotWhenWrittenThenClearErrorAndNoFile) {
  GnuplotFigure figure;
  figure.addRun(writeRun("a", 0.3), "a");
  figure.setGnuplotExecutable((dir_ / "no-such-gnuplot").string());
  const fs::path png = dir_ / "fig.png";
  try {
    figure.write(png.string());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot is needed"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(leftoverTemporaries());
}

TEST_F(GnuplotFigureTest, GivenGnuplotFailsWhenWrittenThenItsExitStatusIsReported) {
  GnuplotFigure figure;
  figure.addRun(writeRun("a", 0.3), "a");
  figure.setGnuplotExecutable("false");  // runs, reads nothing, exits 1
  const fs::path png = dir_ / "fig.png";
  EXPECT_THROW(figure.write(png.string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(png));
}

// A full disk: gnuplot's cairo terminals exit 0 with the figure cut short (measured on a 64 KiB
// tmpfs). A stand-in gnuplot does the same on purpose here.
TEST_F(GnuplotFigureTest, GivenGnuplotCutsTheFigureShortWhenWrittenThenErrorAndNoFile) {
  const fs::path fake = dir_ / "short-gnuplot";
  {
    std::ofstream sh(fake);
    sh << "#!/bin/sh\n"
       << "out=$(sed -n \"s/^set output '\\(.*\\)'$/\\1/p\" | head -n 1)\n"
       << "printf '\\211PNG\\r\\n\\032\\nhalf a figure' > \"$out\"\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  GnuplotFigure figure;
  figure.addRun(writeRun("a", 0.3), "a");
  figure.setGnuplotExecutable(fake.string());
  const fs::path png = dir_ / "fig.png";
  try {
    figure.write(png.string());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("incomplete"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(png.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(leftoverTemporaries());
}

TEST_F(GnuplotFigureTest, GivenUnknownExtensionWhenWrittenThenInvalidArgument) {
  GnuplotFigure figure;
  figure.addRun(writeRun("a", 0.3), "a");
  EXPECT_THROW(figure.write((dir_ / "fig.bmp").string()), std::invalid_argument);
  EXPECT_EQ(GnuplotFigure::terminalFor("a/b.PDF"), "pdfcairo");
}

}  // namespace
}  // namespace slungsim
