// `slungsim report` pages opened in a real browser: Debian's headless chromium (scripts/setup.sh
// installs it; WebGL through SwiftShader, no GPU). The page writes what it did into its DOM
// (report/web/*.js): errors into #report-errors, data-ready when everything drew, each chart's
// data-ink (pixels in its series' colours) and the 3-D canvas's data-time/-vehicle/-load/-colors.
// The tests read the DOM chromium dumps after the scripts ran and its screenshots (PNG, read
// with render/PngReader), and compare the drawn positions with telemetry.csv parsed here.
// Without chromium they fail, unless SLUNGSIM_NO_BROWSER=1 says to skip them (label: browser).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "engine/TelemetrySchema.hpp"
#include "render/PngReader.hpp"
#include "report/ReportTestSupport.hpp"

namespace slungsim::testing {
namespace fs = std::filesystem;
namespace {

constexpr int kWidth = 1280, kHeight = 1000;

std::string chromium() {
  const CliResult r = runShell("command -v chromium 2>/dev/null");
  return r.exit_code == 0 ? r.output.substr(0, r.output.find('\n')) : std::string();
}

#define REQUIRE_BROWSER()                                                                  \
  do {                                                                                     \
    if (chromium().empty()) {                                                              \
      const char* skip = std::getenv("SLUNGSIM_NO_BROWSER");                               \
      if (skip != nullptr && std::string(skip) == "1") GTEST_SKIP() << "no chromium";      \
      FAIL() << "chromium not found: scripts/setup.sh installs it (SLUNGSIM_NO_BROWSER=1 " \
                "skips these tests)";                                                      \
    }                                                                                      \
  } while (0)

/// chromium headless on `url`: the DOM after the scripts ran, and a screenshot into `png`.
/// --virtual-time-budget lets the page's scripts and their promises run to the end before the
/// dump (virtual time only advances when the page is idle; the budget is an upper bound).
std::string browse(const fs::path& profile, const std::string& url, const fs::path& png) {
  const std::string what = "--screenshot=" + png.string() + " --dump-dom";
  const CliResult r = runShell(chromium() +
                               " --headless --no-sandbox --disable-gpu --use-angle=swiftshader"
                               " --enable-unsafe-swiftshader --no-first-run --hide-scrollbars"
                               " --user-data-dir=" +
                               profile.string() + " --window-size=" + std::to_string(kWidth) + "," +
                               std::to_string(kHeight) + " --virtual-time-budget=60000 " + what +
                               " '" + url + "' 2>/dev/null");
  EXPECT_EQ(r.exit_code, 0) << url;
  return r.output;
}

/// Attribute `name` of the first start tag holding the text `anchor` (plain search: the DOM is
/// megabytes of inline data, too much for std::regex's recursion).
std::string attribute(const std::string& dom, const std::string& anchor, const std::string& name) {
  const std::size_t at = dom.find(anchor);
  if (at == std::string::npos) return "";
  const std::size_t open = dom.rfind('<', at), close = dom.find('>', at);
  const std::string tag = dom.substr(open, close - open);
  const std::string key = " " + name + "=\"";
  const std::size_t k = tag.find(key);
  if (k == std::string::npos) return "";
  const std::size_t from = k + key.size();
  return tag.substr(from, tag.find('"', from) - from);
}

std::vector<double> numbers(const std::string& csv_text) {
  std::vector<double> v;
  std::istringstream in(csv_text);
  for (std::string cell; std::getline(in, cell, ',');)
    v.push_back(std::strtod(cell.c_str(), nullptr));
  return v;
}

/// The error box's text (every error and console.error of the page), for failure messages.
std::string errorText(const std::string& dom) {
  const std::size_t box = dom.find("<div id=\"report-errors\"");
  if (box == std::string::npos) return "(no error box)";
  const std::size_t from = dom.find('>', box) + 1;
  return dom.substr(from, dom.find("</div>", from) - from);
}

/// The telemetry groups of a header, as the schema assigns them (what the page must chart).
std::set<std::string> groupsOf(const std::vector<std::string>& header) {
  std::set<std::string> groups;
  for (const std::string& name : header) {
    if (const TelemetryColumnSpec* c = findTelemetryColumn(name)) {
      if (c->group != TelemetryGroup::Time)
        groups.insert(std::string(nameOf(kTelemetryGroupNames, c->group)));
    } else if (linkColumnIndex(name) > 0) {
      groups.insert("links");
    }
  }
  return groups;
}

std::size_t distinctColours(const Image& image, int x0, int y0, int w, int h) {
  std::set<std::uint32_t> seen;
  for (int y = y0; y < y0 + h && y < image.height_px; ++y) {
    for (int x = x0; x < x0 + w && x < image.width_px; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      seen.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
  }
  return seen.size();
}

class ReportBrowser : public ::testing::Test {
 protected:
  // The 3 m, six-link rope of long-cable-abrupt-stop for 12 s: the sawtooth starts at 10 s, so
  // the vehicle is at rest at 1 s and moving along +x at 11.5 s.
  static void SetUpTestSuite() {
    dir_ = new TempDir("report-browser");
    run_ = runWorld(dir_->path, "long-cable-abrupt-stop", "rope", 12.0);
    const CliResult r = runCli("report " + run_.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    csv_ = new Csv(readCsv(run_ / "telemetry.csv"));
  }
  static void TearDownTestSuite() {
    delete csv_;
    delete dir_;
  }
  /// The DOM at slider time `fragment` (#t=...), dumped once per time for all tests; its
  /// screenshot is shotAt(fragment).
  static const std::string& domAt(const std::string& fragment) {
    static std::map<std::string, std::string> doms;
    if (!doms.count(fragment)) {
      doms[fragment] = browse(dir_->path / "profile", url(fragment), shotAt(fragment));
    }
    return doms[fragment];
  }
  static fs::path shotAt(const std::string& fragment) {
    return dir_->path / ("shot" + fragment.substr(1) + ".png");
  }
  static std::string url(const std::string& fragment) {
    return "file://" + (run_ / "report.html").string() + fragment;
  }
  /// The CSV row nearest time t_s and the value of `column` there.
  static std::size_t rowAt(double t_s) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < csv_->rows.size(); ++i) {
      if (std::abs(csv_->rows[i][0] - t_s) < std::abs(csv_->rows[best][0] - t_s)) best = i;
    }
    return best;
  }
  static double at(std::size_t row, const std::string& column) {
    const auto c = std::find(csv_->header.begin(), csv_->header.end(), column);
    return csv_->rows[row][static_cast<std::size_t>(c - csv_->header.begin())];
  }
  static TempDir* dir_;
  static fs::path run_;
  static Csv* csv_;
};
TempDir* ReportBrowser::dir_ = nullptr;
fs::path ReportBrowser::run_;
Csv* ReportBrowser::csv_ = nullptr;

TEST_F(ReportBrowser, RunPageLoadsCleanlyAndDrawsEveryChartAndTheReplay) {
  REQUIRE_BROWSER();
  const std::string& dom = domAt("#t=1");
  ASSERT_EQ(attribute(dom, "<html", "data-ready"), "1") << errorText(dom);
  EXPECT_EQ(attribute(dom, "id=\"report-errors\"", "data-count"), "0") << errorText(dom);
  EXPECT_EQ(attribute(dom, "id=\"report-errors\"", "data-warnings"), "0") << errorText(dom);
  const std::set<std::string> groups = groupsOf(csv_->header);
  EXPECT_EQ(groups.size(), 15u);  // the 14 of the base table and the chain's links
  for (const std::string& g : groups) {
    // A line across a chart's ~430 px plot area is >= 430 pixels of its colour (the core of a
    // 1.25 px antialiased stroke); axes, grid and labels are grey/black and never count.
    const std::string ink = attribute(dom, "data-plot=\"" + g + "\"", "data-ink");
    ASSERT_FALSE(ink.empty()) << "no chart for group " << g;
    EXPECT_GE(std::stol(ink), 300) << g;
  }
  // The 3-D frame: a cleared canvas has 1 colour; ground grid, shaded vehicle, rope, load and
  // antialiased edges give hundreds.
  EXPECT_GE(std::stol(attribute(dom, "data-engine=\"three.js", "data-colors")), 50);
  std::cout << "page load " << attribute(dom, "<html", "data-load-ms") << " ms ("
            << attribute(dom, "<html", "data-timings") << ")\n";
}

TEST_F(ReportBrowser, SliderTimeMovesTheReplayToThatRowAndTheScreenshotsShowIt) {
  REQUIRE_BROWSER();
  std::vector<std::vector<double>> drawn;
  for (const char* fragment : {"#t=1", "#t=11.5"}) {
    const double t = std::stod(std::string(fragment).substr(3));
    const std::string& dom = domAt(fragment);
    const std::string canvas = "data-engine=\"three.js";
    ASSERT_EQ(attribute(dom, "<html", "data-ready"), "1") << errorText(dom);
    const std::size_t row = rowAt(t);
    EXPECT_EQ(std::stod(attribute(dom, canvas, "data-row")), static_cast<double>(row));
    // The drawn positions are the telemetry's doubles (JavaScript numbers, shortest text).
    const std::vector<double> vehicle = numbers(attribute(dom, canvas, "data-drawn-vehicle"));
    const std::vector<double> load = numbers(attribute(dom, canvas, "data-load"));
    ASSERT_EQ(vehicle.size(), 3u);
    ASSERT_EQ(load.size(), 3u);
    EXPECT_EQ(vehicle, (std::vector<double>{at(row, "x"), at(row, "y"), at(row, "z")}));
    EXPECT_EQ(load, (std::vector<double>{at(row, "mass_x"), at(row, "mass_y"), at(row, "mass_z")}));
    drawn.push_back(vehicle);
  }
  EXPECT_GT(std::abs(drawn[1][0] - drawn[0][0]), 0.5);  // 1.5 s into an 8 m/s ramp along +x

  // Screenshots: not blank, and the 3-D view differs between the two times.
  const std::vector<double> rect =
      numbers(attribute(domAt("#t=1"), "data-engine=\"three.js", "data-rect"));
  ASSERT_EQ(rect.size(), 4u);
  const int x0 = static_cast<int>(rect[0]), y0 = static_cast<int>(rect[1]);
  const int w = static_cast<int>(rect[2]), h = static_cast<int>(rect[3]);
  ASSERT_LE(y0 + h, kHeight) << "the 3-D view is below the first screen";
  std::vector<Image> shots;
  for (const char* t : {"#t=1", "#t=11.5"}) {
    domAt(t);
    shots.push_back(readPng(shotAt(t).string()));
    ASSERT_EQ(shots.back().width_px, kWidth);
    EXPECT_GE(distinctColours(shots.back(), 0, 0, kWidth, kHeight), 200u) << t;
    EXPECT_GE(distinctColours(shots.back(), x0, y0, w, h), 50u) << t;
  }
  // Inside the 3-D view: between rest and mid-ramp the rope swings back, the camera follows the
  // vehicle 9 m further, so the grid, the trail and the reference path all move.
  long changed = 0;
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) {
      const std::uint8_t *a = shots[0].pixel(x, y), *b = shots[1].pixel(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 48) ++changed;
    }
  }
  EXPECT_GE(changed, static_cast<long>(w) * h / 200) << "pixels changed in the 3-D view";
}

TEST(ReportBrowserSweep, SweepPageLoadsCleanlyWithItsViewAndTable) {
  REQUIRE_BROWSER();
  TempDir dir("report-browser-sweep");
  std::string experiment = readFile(std::string(SLUNGSIM_SOURCE_DIR) +
                                    "/studies/experiments/rod-length-vs-k-alpha.yaml");
  experiment.replace(experiment.find("duration_s: 20"), 14, "duration_s: 2");
  std::ofstream(dir.path / "rod.yaml") << experiment;
  ASSERT_EQ(runCli("sweep " + (dir.path / "rod.yaml").string() + " --out " +
                   (dir.path / "sweep").string())
                .exit_code,
            0);
  ASSERT_EQ(runCli("report " + (dir.path / "sweep").string()).exit_code, 0);
  const std::string dom =
      browse(dir.path / "profile", "file://" + (dir.path / "sweep/report.html").string(),
             dir.path / "sweep.png");
  ASSERT_EQ(attribute(dom, "<html", "data-ready"), "1") << errorText(dom);
  EXPECT_EQ(attribute(dom, "id=\"report-errors\"", "data-count"), "0") << errorText(dom);
  EXPECT_GE(std::stol(attribute(dom, "data-plot=\"sweep\"", "data-ink")), 100);
  const std::string table = dom.substr(dom.find("id=\"results-table\""));
  const std::string body = table.substr(0, table.find("</tbody>"));
  std::size_t rows = 0;
  for (std::size_t at = body.find("<tr"); at != std::string::npos; at = body.find("<tr", at + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, 13u);  // the head row and the 12 runs
}

}  // namespace
}  // namespace slungsim::testing
