// The README's one-machine recipe with GNU parallel: shard processes running at the same time,
// into one folder (each writes experiment.json and manifest.csv atomically) or into one folder
// each, merged, give the table of a plain `--jobs 2` run byte for byte. Skipped only when GNU
// parallel is not installed (scripts/setup.sh installs it).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cli/CliTestSupport.hpp"
#include "studies/SmallExperiment.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::readFile;
using testing::runCli;
using testing::TempDir;

const char* const kExperiment = testing::kSmallExperiment;

/// A shell command with stderr in the captured output.
CliResult runShell(const std::string& command) {
  return testing::runShell(command + " 2>&1");
}

/// Files left behind under `dir` by an unfinished atomic write (`<name>.tmp<pid>`).
std::vector<std::string> leftoverTemporaries(const fs::path& dir) {
  std::vector<std::string> left;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp") != std::string::npos) {
      left.push_back(entry.path().string());
    }
  }
  return left;
}

struct ParallelShards : ::testing::Test {
  TempDir dir{"parallel"};
  std::string file = (dir.path / "small.yaml").string();
  std::string cli = SLUNGSIM_CLI_PATH;

  void SetUp() override {
    if (runShell("parallel --version").output.find("GNU parallel") == std::string::npos) {
      GTEST_SKIP() << "GNU parallel is not installed (scripts/setup.sh installs it)";
    }
    std::ofstream(file) << kExperiment;
    const auto local = runCli("sweep " + file + " --out " + out("local") + " --jobs 2");
    ASSERT_EQ(local.exit_code, 0) << local.output;
  }
  std::string out(const std::string& name) const { return (dir.path / name).string(); }
};

TEST_F(ParallelShards, FourShardsIntoOneFolderThenMergeGiveTheJobs2Table) {
  const std::string d = out("shared");
  // the README recipe, word for word but for the paths
  const auto r = runShell("parallel -j2 " + cli + " sweep " + file + " --out " + d +
                          " --shard {}/4 ::: 0 1 2 3 && " + cli + " sweep merge " + d);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + d + "/results.csv"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(d + "/results.csv"), readFile(out("local") + "/results.csv"));
  // four processes wrote the folder's manifest at once: whole, and no temporary left
  EXPECT_EQ(readFile(d + "/experiment.json"), readFile(out("local") + "/experiment.json"));
  EXPECT_EQ(readFile(d + "/manifest.csv"), readFile(out("local") + "/manifest.csv"));
  EXPECT_TRUE(leftoverTemporaries(d).empty()) << leftoverTemporaries(d).front();
}

TEST_F(ParallelShards, ShardsInSeparateFoldersMergeIntoANewOne) {
  const auto r = runShell("parallel -j2 " + cli + " sweep " + file + " --out " + out("s{}") +
                          " --shard {}/3 ::: 0 1 2 && " + cli + " sweep merge " + out("s0") + " " +
                          out("s1") + " " + out("s2") + " --out " + out("merged"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(readFile(out("merged") + "/results.csv"), readFile(out("local") + "/results.csv"));
  EXPECT_EQ(readFile(out("merged") + "/manifest.csv"), readFile(out("local") + "/manifest.csv"));
  for (const char* s : {"s0", "s1", "s2"}) EXPECT_FALSE(fs::exists(out(s) + "/results.csv"));
}

}  // namespace
}  // namespace slungsim
