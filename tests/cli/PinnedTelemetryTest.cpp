// The rod worlds are pinned: the SHA-256 of each shipped rod world's telemetry.csv (and of a
// noisy, turbulent, jittered abrupt stop, and a 3-D drag run) as written by the binary built at
// commit c457f5f, before the payload became a list of links (issue "payloads as data"). The
// reshaping had to leave these bytes unchanged, and so must any later change that does not mean
// to change the paper's physics: a deliberate change updates the pin and says why in its commit.
// The hashes are of the Release (GCC) build on the project's machine; a sanitizer build (clang)
// may round differently, so it skips (its physics is checked by every other test).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "CliTestSupport.hpp"

namespace slungsim::testing {
namespace {

struct PinnedRun {
  std::string name;
  std::string args;  ///< world file and overrides
  std::string sha256;
};

std::vector<PinnedRun> pinnedRuns() {
  const std::string noisy =
      " --set input_noise.thrust_variance_N2=0.1 --set sensors.alpha_noise_rad=0.01"
      " --set sensors.position_noise_m=0.02 --set sensors.latency_control_periods=2"
      " --set sensors.jitter_max_ticks=3 --set wind.turbulence.wind20ft_m_s=5"
      " --set 'wind.mean.velocity_m_s=[2,1,0]'";
  return {
      {"abrupt-stop", world("abrupt-stop"),
       "79de407394cee94f38c4a0d502331db1085f48d99bc0ff89bbbdbfdc7c1c8649"},
      {"abrupt-stop-no-feedback", world("abrupt-stop-no-feedback"),
       "279d898265012640ff2543de264755353bb2e377473b93f3ae7a476ccf346180"},
      {"hover", world("hover"), "8a1538039615d43f25fac70a2edc60ee7d1330e8626cb90f619835045a70a7fe"},
      {"hover-paper-literal", world("hover-paper-literal"),
       "3ef9954ae7fd3f8bc87abf3c1bf77de42a4dedf35efd52b11b6f532a48e4db81"},
      {"forward", world("forward"),
       "b06590d13a995944bbf9304adb76fac2558e148181049cb15573d8ffa01001cd"},
      {"free-swing", world("free-swing"),
       "0d5424c02548544f99690214d2cb043ded916bb6435634b0e2f206781ad86d1d"},
      {"crosswind-hover", world("crosswind-hover"),
       "937c4735b2829812b906ff39ed0b62f4a23f4015561efa88e0b59c54a11796cb"},
      {"drag-study", world("drag-study"),
       "ab58c0813ed640a3fb0fbfd151bb84241e1fa259e1a8707476c8c201476d3b03"},
      {"outdoor-sawtooth", world("outdoor-sawtooth"),
       "fec4c1c78cf0d98ddc88dc0800e750697ba7a06eacc5c6ac6c93510527c071a7"},
      {"outdoor-sawtooth-no-feedback", world("outdoor-sawtooth-no-feedback"),
       "8a23de1909675399d1098d10181f85ee483e9343b3530f69ee5e51b0c52ad977"},
      {"x-frame-hover", world("x-frame-hover"),
       "8ea82d49e8d88ec3964f01ffed7e1af62dace39a1765fa39946be6b9191abaf4"},
      {"abrupt-stop-noisy", world("abrupt-stop") + noisy,
       "2a46ed68e18e0172fdbbe0f5581493268f4a61cdb89ad120edf1b55007b0f8f2"},
      {"drag-study-3d",
       world("drag-study") + " --set payload.beta_enabled=true --set initial.beta_rad=0.05",
       "fcabdd89dcbc5021720ca753d3eae8de1afeca1b38b8cd950b8b89db35e9a3c6"},
  };
}

TEST(PinnedTelemetry, RodWorldsWriteTheBytesTheyWroteBeforeThePayloadBecameLinks) {
  if (kSanitizerBuild) GTEST_SKIP() << "pinned for the Release build (see the file comment)";
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("slungsim-pinned-" + std::to_string(getpid()));
  for (const PinnedRun& run : pinnedRuns()) {
    const std::filesystem::path out = root / run.name;
    const CliResult r = runCli("run " + run.args + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << run.name << ": " << r.output;
    // sha256sum (coreutils) rather than a hash written here.
    const CliResult hash = runShell("sha256sum '" + (out / "telemetry.csv").string() + "'");
    ASSERT_EQ(hash.exit_code, 0) << hash.output;
    EXPECT_EQ(hash.output.substr(0, 64), run.sha256) << run.name << " changed its telemetry";
  }
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace slungsim::testing
