#include "engine/OutputFiles.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli/CliTestSupport.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

struct ScratchDir {
  fs::path path;
  explicit ScratchDir(const std::string& tag)
      : path(fs::temp_directory_path() / ("slungsim-" + tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() { fs::remove_all(path); }
};

void touch(const fs::path& p, const std::string& text = "x") {
  std::ofstream(p) << text;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The pid of a process that has exited and been reaped (so it no longer exists).
pid_t deadPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

TEST(OutputFiles, TemporaryNamesCarryThePidOfTheWriter) {
  EXPECT_EQ(temporaryPathFor("/a/b.csv"), "/a/b.csv.tmp" + std::to_string(::getpid()));
}

TEST(OutputFiles, StaleTemporariesOfDeadProcessesAreRemovedAndNothingElse) {
  ScratchDir dir("stale");
  const std::string dead = std::to_string(deadPid());
  touch(dir.path / ("telemetry.csv.tmp" + dead));
  touch(dir.path / ("frame_000001.png.tmp" + dead));
  touch(dir.path / ("summary.json.tmp" + std::to_string(::getpid())));  // a live process: ours
  touch(dir.path / ("init.tmp1"));                                      // pid 1 is alive
  touch(dir.path / "telemetry.csv");
  touch(dir.path / "notes.tmp");     // no pid: not ours to judge
  touch(dir.path / "data.tmp12ab");  // not a pid
  removeStaleTemporaries(dir.path.string());
  EXPECT_FALSE(fs::exists(dir.path / ("telemetry.csv.tmp" + dead)));
  EXPECT_FALSE(fs::exists(dir.path / ("frame_000001.png.tmp" + dead)));
  for (const char* kept : {"init.tmp1", "telemetry.csv", "notes.tmp", "data.tmp12ab"}) {
    EXPECT_TRUE(fs::exists(dir.path / kept)) << kept;
  }
  EXPECT_TRUE(fs::exists(dir.path / ("summary.json.tmp" + std::to_string(::getpid()))));
  removeStaleTemporaries((dir.path / "missing").string());  // not an error
}

TEST(OutputFiles, CommitTogetherRenamesTheWholeSet) {
  ScratchDir dir("commit");
  const std::string a = (dir.path / "a.txt").string(), b = (dir.path / "b.txt").string();
  touch(temporaryPathFor(a), "A");
  touch(temporaryPathFor(b), "B");
  commitTogether(dir.path.string(), {{temporaryPathFor(a), a}, {temporaryPathFor(b), b}});
  EXPECT_EQ(slurp(a), "A");
  EXPECT_EQ(slurp(b), "B");
  EXPECT_FALSE(fs::exists(temporaryPathFor(a)));
}

TEST(OutputFiles, AFailedCommitRemovesItsTemporariesAndNamesTheFile) {
  ScratchDir dir("commitfail");
  const std::string a = (dir.path / "a.txt").string();
  touch(temporaryPathFor(a), "A");
  const std::string missing = (dir.path / "missing.txt").string();
  try {
    commitTogether(dir.path.string(),
                   {{temporaryPathFor(missing), missing}, {temporaryPathFor(a), a}});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.txt"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(temporaryPathFor(a)));
  EXPECT_FALSE(fs::exists(a));
}

TEST(OutputFiles, WriteFileAtomicallyLeavesOnlyTheFinalFile) {
  ScratchDir dir("atomic");
  writeFileAtomically((dir.path / "sub" / "x.json").string(), "{}\n");
  EXPECT_EQ(slurp(dir.path / "sub" / "x.json"), "{}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path / "sub"), fs::directory_iterator()), 1);
}

/// The message of what `f` throws, or "" if it does not throw.
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFiles, AnUnwritableTargetThrowsNamingIt) {
  ScratchDir dir("unwritable");
  // GIVEN a regular file where the target's folder is needed, THEN the error names that folder
  // and why (the OS reason), and nothing is written
  const fs::path blocked = dir.path / "not-a-dir";
  touch(blocked);
  const std::string folder_error =
      errorOf([&] { writeFileAtomically((blocked / "x.json").string(), "{}"); });
  EXPECT_NE(folder_error.find(blocked.string()), std::string::npos) << folder_error;
  EXPECT_NE(folder_error.find("Not a directory"), std::string::npos) << folder_error;
  // GIVEN a folder under the target's name, THEN the rename fails naming the target and the OS
  // reason, and the temporary is removed
  const fs::path occupied = dir.path / "x.json";
  fs::create_directories(occupied / "inside");
  const std::string rename_error = errorOf([&] { writeFileAtomically(occupied.string(), "{}"); });
  EXPECT_NE(rename_error.find("cannot rename " + temporaryPathFor(occupied.string()) + " to " +
                              occupied.string() + ": "),
            std::string::npos)
      << rename_error;
  EXPECT_FALSE(fs::exists(temporaryPathFor(occupied.string())));
  // GIVEN a temporary that cannot be created (its folder is missing), THEN the error names it
  const std::string missing = (dir.path / "missing" / "x.json").string();
  const std::string open_error = errorOf([&] { writeTemporaryFile(missing, "{}"); });
  EXPECT_EQ(open_error, "cannot write " + missing + ": No such file or directory");
}

TEST(OutputFiles, CommitTogetherWaitsForTheFolderLock) {
  // GIVEN the folder's flock held through another descriptor (as a concurrent run would)
  ScratchDir dir("locked");
  const std::string a = (dir.path / "a.txt").string(), b = (dir.path / "b.txt").string();
  touch(temporaryPathFor(a), "A");
  touch(temporaryPathFor(b), "B");
  testing::HeldFolderLock lock(dir.path);
  ASSERT_TRUE(lock.held());
  // WHEN a commit starts, THEN it waits on that lock (the kernel lists this process as blocked
  // on the folder) and renames nothing until the lock is released
  std::thread commit([&] {
    commitTogether(dir.path.string(), {{temporaryPathFor(a), a}, {temporaryPathFor(b), b}});
  });
  bool waiting = false;
  for (int i = 0; i < 30000 && !waiting; ++i) {  // re-read every 10 ms, up to 5 min
    waiting = testing::pidsWaitingForFlockOn(dir.path).count(::getpid()) > 0;
    if (!waiting) ::poll(nullptr, 0, 10);
  }
  const bool renamed_early = fs::exists(a) || fs::exists(b);
  lock.release();
  commit.join();
  EXPECT_TRUE(waiting) << "commitTogether did not wait for the folder's lock";
  EXPECT_FALSE(renamed_early) << "renamed while another descriptor held the folder's lock";
  EXPECT_EQ(slurp(a), "A");
  EXPECT_EQ(slurp(b), "B");
}

}  // namespace
}  // namespace slungsim
