// What a run leaves in its folder: runs that stop early (diverged, interrupted, a fatal rod stop)
// exit with their code and keep whole telemetry rows and a summary; concurrent runs into one
// folder wait for its lock; stale temporaries of dead processes go.

#include <gtest/gtest.h>
#include <signal.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "CliTestSupport.hpp"

namespace slungsim {
namespace {

using testing::countLines;
using testing::fileSize;
using testing::readFile;
using testing::runCli;
using testing::TempDir;
using testing::waitFor;
using testing::world;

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
  // The event: telemetry rows reach the run's temporary file (more than its header, which is
  // written when the file is made; rows follow in blocks), so the loop is running (and the
  // handlers, installed first thing in main, are in place) however loaded the machine is.
  const auto streaming = dir.path / ("telemetry.csv.tmp" + std::to_string(pid));
  const bool running = waitFor(
      dir.path, [&] { return fileSize(streaming) > 0 && countLines(readFile(streaming)) > 10; },
      std::chrono::minutes(5), pid);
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
  // The event: rows in the run's temporary file beyond its header (the writer writes the header
  // when it makes the file, the rows in blocks), so the loop is running and the handlers,
  // installed first thing in main, are in place.
  const auto streaming = dir.path / ("telemetry.csv.tmp" + std::to_string(pid));
  const bool running = waitFor(
      dir.path, [&] { return fileSize(streaming) > 0 && countLines(readFile(streaming)) > 10; },
      std::chrono::minutes(5), pid);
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

}  // namespace
}  // namespace slungsim
