// The rod worlds are pinned: the SHA-256 of each shipped rod world's telemetry.csv (and of a
// noisy, turbulent, jittered abrupt stop, and a 3-D drag run) as written by the binary built at
// commit c457f5f, before the payload became a list of links (issue "payloads as data"). The
// reshaping had to leave these bytes unchanged, and so must any later change that does not mean
// to change the paper's physics: a deliberate change updates the pin and says why in its commit.
// The hashes are of the Release (GCC) build on the project's machine; a sanitizer build (clang)
// may round differently, so it skips (its physics is checked by every other test).
// The speculative hinge stop (engine/VehicleModelStop.cpp, issue "speed where users wait")
// changed the worlds whose rod reaches its stop, and only those: abrupt-stop (and its noisy
// variant), abrupt-stop-no-feedback, drag-study (and its 3-D variant), outdoor-sawtooth and
// outdoor-sawtooth-no-feedback. Bullet's joint limit let the rod pass pi/4 (by up to 0.0095 rad
// in outdoor-sawtooth) and rebound with a restitution of up to 0.2; the stop now ends the step
// on pi/4 and locks inelastically (tests/engine/HingeStopTest.cpp). Each file's first changed
// row is the log row of the first tick the old model passed pi/4; every world whose rod never
// reaches the stop (hover, hover-paper-literal, forward, free-swing, crosswind-hover,
// x-frame-hover) kept its bytes.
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
       "5bc66bef2bbc886a5adb998837330841e3da60618b6400a5367da0c502c1a944"},
      {"abrupt-stop-no-feedback", world("abrupt-stop-no-feedback"),
       "3789116322f1d62aaa46c6fd3f4113c1c9d463a5858b8236454b2a3385bd51dd"},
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
       "b9c9f18259820bbab0f44c0d0a3c7f5efeaf51cbcd8ef99aa4df978be5065e31"},
      {"outdoor-sawtooth", world("outdoor-sawtooth"),
       "6004f2dde6e4cde81946c34c065006d0700a98b6f7aa3aff188d74c1235f9734"},
      {"outdoor-sawtooth-no-feedback", world("outdoor-sawtooth-no-feedback"),
       "8a75a344e505d8ed10d7bccd64862b72e262baf334538c211ff452446dbe894d"},
      {"x-frame-hover", world("x-frame-hover"),
       "8ea82d49e8d88ec3964f01ffed7e1af62dace39a1765fa39946be6b9191abaf4"},
      {"abrupt-stop-noisy", world("abrupt-stop") + noisy,
       "9851630855d4edbccd5fb40f3b82fc38f75c486c69e38e94689d96be06dc18f7"},
      {"drag-study-3d",
       world("drag-study") + " --set payload.beta_enabled=true --set initial.beta_rad=0.05",
       "e6f6726d96f322522d36343b7a20559dee8661c609364ea480a0dddf3ce40e46"},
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
