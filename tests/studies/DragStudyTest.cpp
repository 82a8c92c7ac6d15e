#include "studies/DragStudy.hpp"

#include <gtest/gtest.h>

#include "cli/CliTestSupport.hpp"
#include "engine/Telemetry.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace slungsim {
namespace {

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) out.push_back(line);
  return out;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

DragStudyOptions tinyGrid() {
  DragStudyOptions o;
  o.cd_area_m2 = {0.0, 0.003};
  o.wind_speeds_m_s = {5.0};
  o.gains_m_s_rad = {1.0};
  o.overrides = {"duration_s=17"};  // 4 s after the stop at 13 s is enough for these tests
  return o;
}

TEST(DragStudy, TinyGridWritesOneCsvRowPerCaseWithTheDocumentedColumns) {
  // GIVEN a 2 (C_d*A) x 1 (wind) x 1 (gain) grid and an output folder
  const testing::TempDir out("drag-study-table");
  const std::filesystem::path& dir = out.path;
  DragStudyOptions o = tinyGrid();
  o.out_dir = dir.string();
  // WHEN the study runs
  const DragStudyResult r = DragStudy::run(o);
  // THEN drag_study.csv has the documented header and 2 x 2 excitations = 4 rows
  const std::vector<std::string> rows = lines(readFile(dir / "drag_study.csv"));
  ASSERT_EQ(rows.size(), 1u + 4u);
  const std::vector<std::string> header = split(rows[0]);
  for (const char* col : {"excitation", "cd_area_m2", "wind_speed_m_s", "k_alpha_m_s_rad",
                          "decay_rate_1_s", "peak_alpha_rad"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), col), header.end()) << col;
  }
  EXPECT_EQ(header, DragStudy::columns());
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(split(rows[i]).size(), header.size());
  // AND the rows carry the grid values, with the diameter A = pi D^2 / 4 at C_d 0.47
  ASSERT_EQ(r.cases.size(), 4u);
  EXPECT_EQ(r.cases[0].excitation, "initial_swing");
  EXPECT_EQ(r.cases[1].excitation, "abrupt_stop");
  EXPECT_DOUBLE_EQ(r.cases[2].cd_area_m2, 0.003);
  const double d = r.cases[2].mass_diameter_m;
  EXPECT_NEAR(0.47 * std::numbers::pi * d * d / 4.0, 0.003, 1e-12);
  EXPECT_EQ(r.cases[0].mass_diameter_m, 0.0);
  // AND the alpha feedback damps the initial swing at a positive rate; the peak is alpha(0)
  EXPECT_TRUE(r.cases[0].fit.valid);
  EXPECT_GT(r.cases[0].fit.decay_rate_1_s, 0.5);
  EXPECT_NEAR(r.cases[0].fit.peak_abs_rad, 0.3, 0.05);
  // AND a Markdown summary is written next to it
  EXPECT_NE(readFile(dir / "drag_study.md").find("# Drag-effect study"), std::string::npos);
}

TEST(DragStudy, DrawsTheDecayRateFigureFromADataFileWithEveryLineAndTheLinearEstimate) {
  // GIVEN two C_d*A values, two wind speeds and one gain, with an output folder
  const testing::TempDir out("drag-study-figure");
  const std::filesystem::path& dir = out.path;
  DragStudyOptions o = tinyGrid();
  o.wind_speeds_m_s = {0.0, 5.0};
  o.out_dir = dir.string();
  // WHEN the study runs
  const DragStudyResult r = DragStudy::run(o);
  // THEN the initial swing's figure and its data file are written
  EXPECT_TRUE(std::filesystem::exists(dir / "drag_study_initial_swing.png"));
  const std::vector<std::string> data = lines(readFile(dir / "drag_study_initial_swing.dat"));
  // AND the data file has one block per (wind, gain) with the study's own rates and the
  // estimate rho C_d A V / (2 m) of the base scenario (1.225 kg/m^3, m = 0.1 kg)
  const Scenario base = ScenarioLoader::loadFile(DragStudy::defaultScenarioPath());
  const double rho = base.setup.aero.drag.air_density_kg_m3, m = base.setup.payload.mass_kg;
  ASSERT_EQ(rho, 1.225);
  ASSERT_EQ(m, 0.1);
  std::vector<std::vector<double>> rows;
  std::vector<double> block_wind;
  for (const std::string& line : data) {
    if (line.rfind("# index", 0) == 0) {
      block_wind.push_back(std::stod(line.substr(line.find("wind_speed_m_s ") + 15)));
    }
    if (line.empty() || line[0] == '#') continue;
    std::stringstream fields(line);
    std::vector<double> row;
    for (std::string f; fields >> f;) row.push_back(f == "NaN" ? NAN : std::stod(f));
    row.push_back(block_wind.back());
    rows.push_back(row);
  }
  EXPECT_EQ(block_wind, (std::vector<double>{0.0, 5.0}));
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    const double cda = row[0], wind = row[4];
    EXPECT_NEAR(row[2], rho * cda * wind / (2.0 * m), 1e-15) << cda << " " << wind;
    const auto c = std::find_if(r.cases.begin(), r.cases.end(), [&](const DragStudyCase& k) {
      return k.excitation == "initial_swing" && k.cd_area_m2 == cda && k.wind_speed_m_s == wind;
    });
    ASSERT_NE(c, r.cases.end());
    EXPECT_EQ(row[1], c->fit.decay_rate_1_s);
  }
}

TEST(DragStudy, ResultsDoNotDependOnTheNumberOfThreads) {
  // GIVEN the same tiny grid WHEN run on 1 and on 2 threads THEN the CSV text is identical
  DragStudyOptions one = tinyGrid();
  one.threads = 1;
  DragStudyOptions two = tinyGrid();
  two.threads = 2;
  EXPECT_EQ(DragStudy::run(one).csv, DragStudy::run(two).csv);
}

TEST(DragStudy, ItsScratchFolderIsItsOwnEvenWhenAFolderOfItsPidIsLeftOver) {
  // GIVEN the folder a study without --out used to take (named after the pid), left holding
  // another experiment, as a process whose pid came back would find it
  const auto stale = std::filesystem::temp_directory_path() /
                     ("slungsim-drag-study-" + std::to_string(::getpid()));
  std::filesystem::create_directories(stale);
  std::ofstream(stale / "experiment.json")
      << R"({"format": "slungsim-sweep-1", "name": "other", "source": "x.yaml", "base": "hover",)"
      << R"( "hash": "0123456789abcdef", "swept_keys": [], "has_seeds": false, "runs": []})";
  // WHEN a study runs without an output folder THEN it runs, and leaves that folder alone
  DragStudyOptions o = tinyGrid();
  o.cd_area_m2 = {0.0};
  EXPECT_EQ(DragStudy::run(o).cases.size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(stale / "experiment.json"));
  std::filesystem::remove_all(stale);
}

TEST(DragStudy, RejectsNegativeGridValues) {
  DragStudyOptions o = tinyGrid();
  o.cd_area_m2 = {-0.001};
  EXPECT_THROW(DragStudy::run(o), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim

namespace slungsim {
namespace {

TEST(DragStudy, ItsRunsAreTheShippedExperimentFile) {
  // The study's default grid, built in code, is run for run the shipped experiment file.
  const Experiment in_code = DragStudy::experiment(DragStudyOptions{}, 0.47);
  const Experiment shipped = ExperimentLoader::loadFile(std::string(SLUNGSIM_SOURCE_DIR) +
                                                        "/studies/experiments/drag-study.yaml");
  const auto a = expandRuns(in_code), b = expandRuns(shipped);
  ASSERT_EQ(a.size(), 30u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id) << i;
    EXPECT_EQ(a[i].overrides, b[i].overrides) << i;
  }
  EXPECT_EQ(in_code.keep_telemetry, shipped.keep_telemetry);
}

TEST(DragStudy, OnTheSweepEngineItFitsTheSameNumbersAsFromTheRunInMemory) {
  // GIVEN one study point run through the sweep (telemetry written, read back for the fit)
  DragStudyOptions o = tinyGrid();
  o.cd_area_m2 = {0.003};
  const DragStudyResult study = DragStudy::run(o);
  ASSERT_EQ(study.cases.size(), 2u);
  // WHEN the same run is made directly, its samples kept in memory (how the study fitted before)
  std::vector<std::string> overrides = o.overrides;
  overrides.push_back("drag.mass_diameter_m=" + formatNumber(study.cases[0].mass_diameter_m));
  overrides.push_back("wind.mean.speed_m_s=5");
  overrides.push_back("controller.gains.k_alpha_m_s_rad=1");
  const RunOutput direct =
      runScenario(ScenarioLoader::loadFile(DragStudy::defaultScenarioPath(), overrides));
  std::vector<double> t, a;
  for (const SimSample& s : direct.telemetry.samples()) {
    if (!t.empty() && !(s.t_s > t.back())) continue;
    t.push_back(s.t_s);
    a.push_back(s.vehicles.front().alpha_rad);
  }
  // THEN the initial-swing fit over the study's window is the same to the last bit
  DecayFitOptions fit;
  fit.start_s = study.cases[0].window_start_s;
  fit.end_s = study.cases[0].window_end_s;
  fit.start_is_extremum = true;  // released from rest at t = 0
  const DecayEstimate expected = DecayFit::fit(t, a, fit);
  ASSERT_TRUE(expected.valid);
  EXPECT_EQ(study.cases[0].fit.decay_rate_1_s, expected.decay_rate_1_s);
  EXPECT_EQ(study.cases[0].fit.peak_abs_rad, expected.peak_abs_rad);
  EXPECT_EQ(study.cases[0].fit.amplitudes_used, expected.amplitudes_used);
}

}  // namespace
}  // namespace slungsim
