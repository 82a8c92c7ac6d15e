// The slungsim CLI as a user sees it: outputs, exit codes, messages.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <array>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "CliTestSupport.hpp"

namespace slungsim {
namespace {

using testing::fileSize;
using testing::readFile;
using testing::runCli;
using testing::TempDir;
using testing::waitFor;
using testing::world;

int countLines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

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

TEST(Cli, BadScenarioValueExitsTwoWithLocationAndWritesNothing) {
  TempDir dir("bad");
  const auto r = runCli("run " + world("hover") + " --set payload.mass_kg=-1 --out " +
                        (dir.path / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: --set payload.mass_kg=-1: key 'payload.mass_kg': expected a "
                          "number in (0, 1e+06], got \"-1\""),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "out"));
}

TEST(Cli, UnknownKeyInAFileNamesFileLineAndKey) {
  TempDir dir("unknown");
  const auto file = dir.path / "w.yaml";
  std::ofstream(file) << "name: w\nvehicle:\n  mass_kg: 0.6\n  wings: 2\n";
  const auto r = runCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(file.string() + ":4:3: key 'vehicle.wings': unknown key"),
            std::string::npos)
      << r.output;
}

TEST(Cli, MissingFileAndYamlSyntaxErrorExitTwo) {
  EXPECT_EQ(runCli("run /nonexistent.yaml").exit_code, 2);
  TempDir dir("syntax");
  const auto file = dir.path / "broken.yaml";
  std::ofstream(file) << "name: [unclosed\n";
  const auto r = runCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("YAML syntax error"), std::string::npos) << r.output;
}

TEST(Cli, ControlRateThatIsNotAWholeNumberOfTicksIsRejected) {
  const auto r = runCli("validate hover --set rates.control_hz=300");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("key 'rates.control_hz'"), std::string::npos) << r.output;
}

TEST(Cli, DivergedRunExitsThreeAndKeepsTelemetry) {
  // GIVEN open-loop thrust of 3x hover: the vehicle accelerates up at ~2 g and passes 20 m/s
  TempDir dir("diverge");
  const auto r = runCli(
      "run free-swing --set controller.gains.hover_thrust_fraction=3 "
      "--set limits.max_speed_m_s=20 --out " +
      dir.path.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("diverged at t = "), std::string::npos) << r.output;
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_EQ(summary["status"], "diverged");
  // v = 2 g t reaches 20 m/s at ~1.02 s: telemetry covers the run up to there
  const double t_end = summary["simulated_time_s"].get<double>();
  EXPECT_NEAR(t_end, 20.0 / (2 * 9.81), 0.05);
  const std::string csv = readFile(dir.path / "telemetry.csv");
  EXPECT_GT(countLines(csv), 900);  // 1 kHz log in this world
}

TEST(Cli, InterruptStopsCleanlyAndKeepsTelemetry) {
  // GIVEN a long run, WHEN it receives SIGINT while it is simulating, THEN it exits 130 with
  // telemetry and a summary saying interrupted
  TempDir dir("sigint");
  const std::string cmd = std::string(SLUNGSIM_CLI_PATH) +
                          " run hover --set duration_s=100000 --out " + dir.path.string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + cmd + " >/dev/null 2>&1").c_str(), nullptr);
    _exit(127);
  }
  // The event: telemetry rows reach the run's temporary file, so the loop is running (and the
  // handlers, installed first thing in main, are in place) however loaded the machine is.
  const auto streaming = dir.path / ("telemetry.csv.tmp" + std::to_string(pid));
  const bool running = waitFor(
      dir.path, [&] { return fileSize(streaming) > 0; }, std::chrono::minutes(5), pid);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(running) << "the run never started streaming telemetry";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_LT(summary["simulated_time_s"].get<double>(), 100000.0);
  const std::string csv = readFile(dir.path / "telemetry.csv");
  EXPECT_GT(countLines(csv), 10);
  // Whole rows only, ending at the summary's time.
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  const std::string last_row = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_DOUBLE_EQ(std::stod(last_row), summary["simulated_time_s"].get<double>());
  EXPECT_FALSE(std::filesystem::exists(streaming));
}

/// The data rows of a telemetry CSV (the header removed), each with its newline.
std::vector<std::string> dataRows(const std::string& csv) {
  std::vector<std::string> rows;
  size_t at = csv.find('\n');
  while (at != std::string::npos && at + 1 < csv.size()) {
    const size_t next = csv.find('\n', at + 1);
    if (next == std::string::npos) break;
    rows.push_back(csv.substr(at + 1, next - at));
    at = next;
  }
  return rows;
}

/// `dir` holds the telemetry and the summary of one run that stopped at its summary's tick: the
/// summary's status is `status`, the telemetry has a row every `log_period_ticks` ticks before
/// the last tick plus the final state (ceil(ticks / P) + 1 rows, the tick contract), whole rows
/// only, the last at the summary's time, and no temporary is left.
void expectOneRunStoppedAt(const std::filesystem::path& dir, const std::string& status,
                           int log_period_ticks) {
  const auto summary = nlohmann::json::parse(readFile(dir / "summary.json"));
  EXPECT_EQ(summary["status"], status);
  const std::string csv = readFile(dir / "telemetry.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  const std::vector<std::string> rows = dataRows(csv);
  const long ticks = summary["ticks"].get<long>();
  EXPECT_EQ(static_cast<long>(rows.size()), (ticks + log_period_ticks - 1) / log_period_ticks + 1)
      << ticks << " ticks";
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(std::stod(rows.back()), summary["simulated_time_s"].get<double>());
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST(Cli, SigtermDuringARunStopsCleanlyAndKeepsTelemetry) {
  // GIVEN a long run, WHEN it receives SIGTERM while it is simulating, THEN it exits 130 with
  // the telemetry and the summary of the same interrupted run.
  TempDir dir("sigterm");
  const pid_t pid =
      testing::spawnCli({"run", "hover", "--set", "duration_s=100000", "--out", dir.path.string()},
                        dir.path / "stderr.txt");
  ASSERT_GT(pid, 0);
  // The event: bytes in the run's temporary file (the writer flushes in 64 KiB blocks, so the
  // first bytes mean rows), so the loop is running and the handlers, installed first thing in
  // main, are in place.
  const auto streaming = dir.path / ("telemetry.csv.tmp" + std::to_string(pid));
  const bool running = waitFor(
      dir.path, [&] { return fileSize(streaming) > 0; }, std::chrono::minutes(5), pid);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(running) << "the run never started streaming telemetry";
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130) << readFile(dir.path / "stderr.txt");
  expectOneRunStoppedAt(dir.path, "interrupted", 10);  // hover logs at 100 Hz of 1 kHz
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_GT(summary["ticks"].get<long>(), 10);
  EXPECT_LT(summary["simulated_time_s"].get<double>(), 100000.0);
}

TEST(Cli, SignalRightAfterStartIsHandledNotFatal) {
  // GIVEN a run that gets SIGTERM the moment its handlers are in place, before it has loaded
  // its scenario (the earliest a signal can be handled; before that the default action ends a
  // process that has written nothing). The test hook SLUNGSIM_TEST_SIGTERM_AT_START makes the
  // process send it to itself at exactly that point (bin/slungsim.cpp), so the case is provoked
  // every time, not when a race happens to land there.
  TempDir dir("sigearly");
  const auto r =
      testing::runShell("SLUNGSIM_TEST_SIGTERM_AT_START=1 " + std::string(SLUNGSIM_CLI_PATH) +
                        " run hover --set duration_s=100000 --out " + dir.path.string() + " 2>&1");
  // THEN the stop is honoured at the end of the first tick (the loop checks the request after
  // each one): exit 130, a summary of 1 tick and its telemetry, the rows of ticks 0 and 1.
  // Without the handlers the process dies of the signal (the shell then reports 143).
  ASSERT_EQ(r.exit_code, 130) << r.output;
  EXPECT_NE(r.output.find("status interrupted"), std::string::npos) << r.output;
  expectOneRunStoppedAt(dir.path, "interrupted", 10);
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_EQ(summary["ticks"], 1);
  EXPECT_DOUBLE_EQ(summary["simulated_time_s"].get<double>(), 0.001);
}

TEST(Cli, ARodThatHitsAFatalStopExitsFourAndKeepsTelemetry) {
  // GIVEN the open-loop free swing from alpha = 0.5 rad at 6 rad/s (JointLimitTest's swing: it
  // passes pi/4), WHEN the stop is fatal, THEN the run ends at the stop with exit 4
  TempDir dir("rodlimit");
  const std::string swing =
      "run free-swing --set initial.alpha_rad=0.5 "
      "--set initial.alpha_rate_rad_s=6 --set duration_s=2 ";
  const auto r = runCli(swing + "--set payload.alpha_limit.fatal=true --out " + dir.path.string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("rod reached its mechanical stop (0.785398 rad) at t = "),
            std::string::npos)
      << r.output;
  expectOneRunStoppedAt(dir.path, "rod_limit_hit", 1);  // free-swing logs every tick
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  // The hinge has 0.285 rad to go at no more than 6 rad/s (gravity slows it): >= 47.5 ms; well
  // before 2 s (measured: 0.056 s).
  const double t_end = summary["simulated_time_s"].get<double>();
  EXPECT_GE(t_end, (M_PI / 4 - 0.5) / 6.0);
  EXPECT_LT(t_end, 0.5);
  // AND the same swing with a non-fatal stop completes (the stop ends the run, not the swing).
  TempDir free_dir("rodlimit-free");
  const auto free_run = runCli(swing + "--out " + free_dir.path.string());
  EXPECT_EQ(free_run.exit_code, 0) << free_run.output;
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

/// The last data row's x, y, z of a telemetry CSV.
std::array<double, 3> lastPosition(const std::string& csv) {
  const std::string row = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  std::array<double, 3> p{};
  size_t at = row.find(',') + 1;  // skip t
  for (double& v : p) {
    size_t used = 0;
    v = std::stod(row.substr(at), &used);
    at += used + 1;
  }
  return p;
}

TEST(Cli, ConcurrentRunsIntoOneFolderWaitForItsLockAndLeaveOneConsistentSet) {
  // GIVEN the output folder's lock held by the test, and two runs into that folder with
  // different seeds (noisy inputs, so the seeds give different flights)
  TempDir dir("concurrent");
  testing::HeldFolderLock lock(dir.path);
  ASSERT_TRUE(lock.held());
  std::vector<pid_t> pids;
  for (int seed : {1, 2}) {
    pids.push_back(testing::spawnCli(
        {"run", "hover", "--set", "duration_s=0.5", "--set", "input_noise.thrust_variance_N2=0.5",
         "--set", "seed=" + std::to_string(seed), "--out", dir.path.string()},
        dir.path / ("stderr" + std::to_string(seed) + ".txt")));
    ASSERT_GT(pids.back(), 0);
  }
  // WHEN both have simulated, THEN both wait for the lock to rename their files (the kernel
  // lists them as blocked on it), with their temporaries written and nothing under a final
  // name yet: the two runs overlap in their commit every time, not when the scheduler lets them.
  const bool both_wait = testing::waitUntilBlockedOnFlock(dir.path, pids, std::chrono::minutes(5));
  const bool nothing_final = !std::filesystem::exists(dir.path / "telemetry.csv") &&
                             !std::filesystem::exists(dir.path / "summary.json");
  for (pid_t pid : pids) {
    for (const char* file : {"telemetry.csv.tmp", "summary.json.tmp"}) {
      EXPECT_TRUE(std::filesystem::exists(dir.path / (file + std::to_string(pid)))) << file << pid;
    }
  }
  lock.release();
  for (pid_t pid : pids) EXPECT_EQ(testing::waitExitCode(pid), 0);
  ASSERT_TRUE(both_wait) << "a run renamed its files without waiting for the folder's lock";
  EXPECT_TRUE(nothing_final) << "a file was renamed while the test held the folder's lock";
  // AND the folder holds the telemetry and the summary of the same run: the summary's final
  // position is the telemetry's last row, its tick count gives the row count.
  expectOneRunStoppedAt(dir.path, "completed", 10);
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  const auto p = lastPosition(readFile(dir.path / "telemetry.csv"));
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(summary["metrics"]["final_position_m"][i].get<double>(), p[i]);
}

TEST(Cli, ARunRemovesStaleTemporariesOfDeadProcesses) {
  // GIVEN temporaries left by a process that was killed (its pid no longer exists)
  TempDir dir("stale");
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const auto stale = dir.path / ("telemetry.csv.tmp" + std::to_string(dead));
  std::ofstream(stale) << "t,x\n0,";
  // WHEN a run writes into that folder, THEN they are gone and the outputs are complete
  const auto r = runCli("run hover --set duration_s=0.2 --out " + dir.path.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(dir.path / "summary.json"));
}

// Issue 12 (items 3, 4, 7, 8, 10): bad numbers are rejected by the loader, at the --set, before
// anything runs or is written; `validate` says the same as `run`.
TEST(Cli, BadNumbersExitTwoAtTheSetBeforeAnythingRuns) {
  TempDir dir("badnumbers");
  const std::vector<std::string> sets = {"sensors.latency_control_periods=2147483647",
                                         "sensors.latency_control_periods=1e12",
                                         "reference.cycles=2147483647",
                                         "seed=1e19",
                                         "seed=.inf",
                                         "vehicle.mass_kg=.inf",
                                         "payload.rod_length_m=.inf",
                                         "initial.yaw_rad=.inf",
                                         "gravity_m_s2=.inf",
                                         "duration_s=1e9",
                                         "duration_s=.inf",
                                         "rates.physics_hz=1e9",
                                         "controller.gains.max_tilt_rad=2",
                                         "wind.mean.from_azimuth_deg=1e308",
                                         "wind.mean.speed_m_s=1e308",
                                         "initial.alpha_rad=1.0",
                                         "initial.beta_rad=0.1",
                                         "initial.beta_rate_rad_s=0.5",
                                         "duration_s=",
                                         "duration_s=~"};
  // `run` with a sample (each run is a process start); `validate` with all of them.
  const std::vector<std::string> run_too = {"sensors.latency_control_periods=2147483647",
                                            "reference.cycles=2147483647", "vehicle.mass_kg=.inf",
                                            "initial.beta_rad=0.1", "duration_s="};
  for (const std::string& set : sets) {
    const bool run = std::find(run_too.begin(), run_too.end(), set) != run_too.end();
    for (const std::string command : {"validate", "run"}) {
      if (command == "run" && !run) continue;
      const auto out = dir.path / "out";
      const auto r = runCli(command + " abrupt-stop --set '" + set + "'" +
                            (command == "run" ? " --out " + out.string() : std::string()));
      EXPECT_EQ(r.exit_code, 2) << command << " " << set << ": " << r.output;
      EXPECT_NE(r.output.find("error: --set " + set + ": key '"), std::string::npos)
          << command << " " << set << ": " << r.output;
      EXPECT_FALSE(std::filesystem::exists(out)) << set;
    }
  }
}

TEST(Cli, HugeSetListIndexIsAPositionedUsageError) {
  const auto r = runCli("validate hover --set initial.position_m.99999999999999999999=1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --set initial.position_m.99999999999999999999=1: key "
                          "'initial.position_m.99999999999999999999': list index "),
            std::string::npos)
      << r.output;
}

TEST(Cli, TextThatIsNotUtf8IsRejectedBeforeAnythingIsWritten) {
  TempDir dir("utf8");
  const auto out = dir.path / "out";
  auto r = runCli("run hover --set 'name=\xff' --set duration_s=0.1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --set name=\\xff: not valid UTF-8 text"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto bad_path = dir.path / "w\xff.yaml";
  std::filesystem::copy_file(world("hover"), bad_path);
  r = runCli("run '" + bad_path.string() + "' --set duration_s=0.1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("w\\xff.yaml: the scenario path is not valid UTF-8"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, MisspeltWorldGetsASuggestionAndTheListOfWorlds) {
  const auto r = runCli("validate hovr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: hovr: no such file, and no shipped world of that name; did you "
                          "mean 'hover'? (shipped worlds: abrupt-stop-no-feedback, abrupt-stop, "),
            std::string::npos)
      << r.output;
}

TEST(Cli, SurprisingYamlIsRejectedWithAPosition) {
  TempDir dir("yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"just a scalar\n", ":1:1: expected a mapping of keys at the top level"},
      {"- a\n- b\n", ":1:1: expected a mapping of keys at the top level"},
      {"", ":1:1: expected a mapping of keys at the top level"},
      {"duration_s: 30\nduration_s: 5\n", ":2:1: key 'duration_s': duplicate key (first given at "},
      {"name: a\n---\nname: b\n", ":3:1: a second YAML document"},
      {"name: a\nduration_s: ~\n",
       ":2:1: key 'duration_s': expected a number in (0, 1e+07], got null"}};
  for (const auto& [text, message] : cases) {
    const auto file = dir.path / "w.yaml";
    std::ofstream(file) << text;
    const auto r = runCli("validate " + file.string());
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_NE(r.output.find("error: " + file.string() + message), std::string::npos)
        << text << r.output;
  }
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
