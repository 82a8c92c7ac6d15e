// The slungsim CLI as a user sees it: outputs, exit codes, messages. Bad input is in
// CliInputErrorTest.cpp; runs that stop early, the run folder's lock and its temporaries in
// CliRunFolderTest.cpp.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "CliTestSupport.hpp"

namespace slungsim {
namespace {

using testing::countLines;
using testing::readFile;
using testing::runCli;
using testing::TempDir;
using testing::world;

TEST(Cli, RunWritesTelemetryAndSummary) {
  TempDir dir("run");
  const auto r = runCli("run " + world("hover") + " --set duration_s=2 --out " + dir.path.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = readFile(dir.path / "telemetry.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  // The columns the issue requires, in this order, at the start of the header.
  EXPECT_EQ(header.rfind("t,x,y,z,vx,vy,vz,roll,pitch,yaw,p,q,r,alpha,alpha_dot,beta,beta_dot,", 0),
            0u);
  for (const char* col : {"thrust", "tau_roll", "tau_pitch", "tau_yaw", "x_ref", "vx_ref", "z_ref",
                          "wind_x", "wind_y", "wind_z"}) {
    EXPECT_NE(header.find(std::string(",") + col + ","), std::string::npos) << col;
  }
  EXPECT_EQ(countLines(csv), 1 + 201);  // header + 100 Hz over [0, 2] s inclusive
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_EQ(summary["scenario"], "hover");
  EXPECT_EQ(summary["controller"], "sliding-mode");
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["rates"]["physics_hz"], 1000.0);
  EXPECT_EQ(summary["rates"]["control_hz"], 250.0);
  EXPECT_EQ(summary["ticks"], 2000);
  EXPECT_DOUBLE_EQ(summary["simulated_time_s"].get<double>(), 2.0);
  for (const char* key : {"wall_time_s", "real_time_factor"}) EXPECT_TRUE(summary.contains(key));
  for (const char* key : {"final_position_m", "alpha_peak_rad", "alpha_rms_rad",
                          "alpha_settling_time_s", "tracking_error_rms_m"}) {
    EXPECT_TRUE(summary["metrics"].contains(key)) << key;
  }
  // No temporary files are left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir.path)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST(Cli, ShippedWorldsAreFoundByName) {
  TempDir dir("name");
  const auto r = runCli("run hover --set duration_s=0.1 --out " + dir.path.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(Cli, ListShowsControllersAndWorlds) {
  const auto r = runCli("list");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* name : {"sliding-mode", "constant", "hover", "abrupt-stop-no-feedback"}) {
    EXPECT_NE(r.output.find(name), std::string::npos) << name;
  }
}

TEST(Cli, ListShowsAControllersGainTableWithItsDefaults) {
  const auto r = runCli("list --gains sliding-mode");
  EXPECT_EQ(r.exit_code, 0);
  // Table 1 values and the documented default slopes
  for (const char* line : {"k_z_N = 0.44", "k_x_m_s2 = 0.89", "k_tau_Nm = 1.53",
                           "lambda_theta_1_s = 20", "k_alpha_m_s_rad = 1"}) {
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  }
  EXPECT_EQ(runCli("list --gains nope").exit_code, 2);
}

TEST(Cli, ListShowsTheTeamLawsAndTheirGains) {
  const auto r = runCli("list");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* name : {"team laws", "cooperative-geometric", "decentralized:sliding-mode",
                           "preset: swing-feedback"}) {
    EXPECT_NE(r.output.find(name), std::string::npos) << name << "\n" << r.output;
  }
  // the cooperative law's defaults (controllers/CooperativeGeometricTeam.hpp)
  const auto gains = runCli("list --gains cooperative-geometric");
  EXPECT_EQ(gains.exit_code, 0) << gains.output;
  for (const char* line : {"swing_feedback_m_s_rad = 0", "splay_angle_rad = 0",
                           "preset swing-feedback: swing_feedback_m_s_rad=0.5"}) {
    EXPECT_NE(gains.output.find(line), std::string::npos) << line << "\n" << gains.output;
  }
  const auto typo = runCli("list --gains cooperative-geometrik");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.output.find("cooperative-geometric"), std::string::npos) << typo.output;
}

TEST(Cli, ValidatePrintsTheRates) {
  const auto r = runCli("validate abrupt-stop");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("physics 1000 Hz, control 250 Hz = every 4 ticks"), std::string::npos)
      << r.output;
}

TEST(Cli, VideoSettingsOnRunWithoutVideoAreAUsageError) {
  // GIVEN `run` with a camera but no --video, THEN it is rejected rather than silently ignored
  const auto r = runCli("run hover --camera side");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--camera requires --video"), std::string::npos) << r.output;
}

TEST(Cli, ACleanRunReportsNoControllerFailSafes) {
  // The loader's number domains keep non-finite measurements out of every scenario, so the
  // counting itself is tested in the engine (SensorModel.NonFiniteMeasurements...); here the
  // summary's warnings block and the absence of a warning line.
  TempDir dir("failsafe");
  // AND a clean run has a zero count, a null time and no warning (2 s: in the first 0.04 s the
  // climb from the ground commands rotors to a bound, which in a 0.2 s run is 20 % of it and
  // rightly warned about)
  const auto clean =
      runCli("run " + world("hover") + " --set duration_s=2 --out " + dir.path.string());
  ASSERT_EQ(clean.exit_code, 0) << clean.output;
  const auto quiet = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_EQ(quiet["warnings"]["controller_failsafe"], 0);
  EXPECT_TRUE(quiet["warnings"]["first_failsafe_time_s"].is_null());
  EXPECT_EQ(clean.output.find("warning"), std::string::npos) << clean.output;
}

TEST(Cli, UsageErrorExitsTwo) {
  EXPECT_EQ(runCli("run").exit_code, 2);
}

TEST(Cli, EveryCommandsHelpStatesWhereItsOutputGoesTheSameWay) {
  // Every --out / -o says its default (CLI11's "=value", or "(default: ...)" when it depends)
  // or that it is required (CLI11's REQUIRED, or "(required ...)" when it depends); no flag
  // shows CLI11's "{false}" (a "!--no-hud" flag bound to a bool did).
  for (const char* command : {"run", "render", "plot", "plot-sweep", "reproduce", "sweep",
                              "sweep merge", "sweep slurm", "study drag"}) {
    const auto help = runCli(std::string(command) + " --help");
    ASSERT_EQ(help.exit_code, 0) << command << ": " << help.output;
    EXPECT_EQ(help.output.find("{false}"), std::string::npos) << command << ":\n" << help.output;
    EXPECT_EQ(help.output.find("{true}"), std::string::npos) << command << ":\n" << help.output;
    std::istringstream lines(help.output);
    std::string line, next;
    int outs = 0;
    std::getline(lines, line);
    while (std::getline(lines, next)) {
      const std::string opt = line.substr(0, line.find_first_not_of(' '));
      const std::string trimmed = line.substr(opt.size());
      if (trimmed.rfind("--out ", 0) == 0 || trimmed.rfind("-o,", 0) == 0) {
        ++outs;
        const std::string text = line + " " + next;  // CLI11 may wrap the description
        const bool said = text.find("--out TEXT=") != std::string::npos ||
                          text.find("(default:") != std::string::npos ||
                          text.find("REQUIRED") != std::string::npos ||
                          text.find("(required") != std::string::npos;
        EXPECT_TRUE(said) << command << ": " << line;
      }
      line = next;
    }
    EXPECT_EQ(outs, 1) << command << ":\n" << help.output;
  }
  // The file outputs answer to --out as well as -o.
  EXPECT_NE(runCli("plot --help").output.find("-o,--output,--out"), std::string::npos);
}

TEST(Cli, ReproduceWithAnUnknownCaseIsAUsageError) {
  TempDir dir("repro-case");
  const auto out = dir.path / "out";
  const auto r = runCli("reproduce --case hover_sm --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --case hover_sm: unknown reproduction case; did you mean "
                          "'hover-sm'? (known cases: hover-sm, "),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, GainTableShowsEachGainsDomainAndMisspeltControllersGetASuggestion) {
  const auto r = runCli("list --gains sliding-mode");
  EXPECT_NE(
      r.output.find("max_tilt_rad = 0.785398  - desired tilt clamp (a number in (0, 1.5708))"),
      std::string::npos)
      << r.output;
  const auto typo = runCli("list --gains lqrr");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.output.find("error: --gains lqrr: unknown controller; did you mean 'lqr'?"),
            std::string::npos)
      << typo.output;
}

}  // namespace
}  // namespace slungsim
