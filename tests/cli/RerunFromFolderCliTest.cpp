// Every run folder is re-runnable from itself: `slungsim run RUN_DIR/scenario.yaml` writes the
// same telemetry bytes as the run that wrote it, for every shipped world and for a sweep row, and
// summary.json records the SHA-256 of that scenario.yaml (checked against sha256sum, an
// independent implementation).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "CliTestSupport.hpp"

namespace slungsim::testing {
namespace {

namespace fs = std::filesystem;

std::set<std::string> shippedWorldNames() {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(std::string(SLUNGSIM_SOURCE_DIR) + "/worlds")) {
    if (e.path().extension() == ".yaml") names.insert(e.path().stem().string());
  }
  return names;
}

/// Runs `DIR/scenario.yaml` into `again` and expects the telemetry and scenario.yaml of `dir`.
void expectRerunReproduces(const fs::path& dir, const fs::path& again, const std::string& what) {
  const CliResult rerun =
      runCli("run " + (dir / "scenario.yaml").string() + " --out " + again.string());
  ASSERT_EQ(rerun.exit_code, 0) << what << ": " << rerun.output;
  EXPECT_EQ(readFile(again / "telemetry.csv"), readFile(dir / "telemetry.csv"))
      << what << ": the rerun from its folder wrote other telemetry";
  EXPECT_EQ(readFile(again / "scenario.yaml"), readFile(dir / "scenario.yaml"))
      << what << ": the resolved scenario is not a fixed point";
  const auto summary = nlohmann::json::parse(readFile(dir / "summary.json"));
  const CliResult hash = runShell("sha256sum '" + (dir / "scenario.yaml").string() + "'");
  ASSERT_EQ(hash.exit_code, 0) << hash.output;
  EXPECT_EQ(summary.at("scenario_sha256").get<std::string>(), hash.output.substr(0, 64)) << what;
}

TEST(RerunFromFolder, EveryShippedWorldRunsAgainByteForByteFromItsScenarioYaml) {
  TempDir root("rerun");
  for (const std::string& name : shippedWorldNames()) {
    // 1.5 s: past the start of every world's first event that matters for coverage here (the
    // runs are short so the test is; both runs use the same horizon).
    const fs::path first = root.path / name / "first";
    const CliResult r =
        runCli("run " + world(name) + " --set duration_s=1.5 --out " + first.string());
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.output;
    expectRerunReproduces(first, root.path / name / "again", name);
  }
}

TEST(RerunFromFolder, ASweepRowRunsAgainByteForByteFromItsScenarioYaml) {
  TempDir root("rerun-sweep");
  const fs::path experiment = root.path / "small.yaml";
  std::ofstream(experiment) << "name: small\nbase: abrupt-stop\nset:\n  duration_s: 1\n"
                               "  input_noise.thrust_variance_N2: 0.05\n"
                               "grid:\n  controller.gains.k_alpha_m_s_rad: [0, 0.5]\nseeds: 2\n"
                               "outputs: [summary, telemetry]\n";
  const fs::path out = root.path / "sweep";
  const CliResult r = runCli("sweep " + experiment.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int rows = 0;
  for (const auto& run : fs::directory_iterator(out / "runs")) {
    ASSERT_TRUE(fs::exists(run.path() / "scenario.yaml")) << run.path();
    if (rows++ > 0) continue;  // one row suffices; each is written by the same code
    expectRerunReproduces(run.path(), root.path / "again", run.path().filename().string());
  }
  EXPECT_EQ(rows, 4);
}

}  // namespace
}  // namespace slungsim::testing
