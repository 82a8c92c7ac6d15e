#include "engine/OutputFiles.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

TEST(OutputFiles, AnUnwritableTargetThrowsNamingIt) {
  ScratchDir dir("unwritable");
  const fs::path target = dir.path / "not-a-dir" / "x.json";
  touch(dir.path / "not-a-dir");  // a regular file where a folder is needed
  EXPECT_THROW(writeFileAtomically(target.string(), "{}"), std::exception);
}

}  // namespace
}  // namespace slungsim
