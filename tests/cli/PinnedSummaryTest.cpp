// Every shipped world's summary metrics are pinned: the SHA-256 of the "metrics" block of its
// summary.json as written by the binary built at commit 2daaa67 (main before this test existed).
// PinnedTelemetryTest pins the samples; this pins what the metrics make of them (peaks and their
// times, settling times, the values 1 s after a peak, efforts, the abrupt stops), which
// telemetry bytes alone do not: a refactor of the metrics or of summaryJson that changes a
// number fails here. A deliberate change updates the pin and says why in its commit; a new
// world needs its pin (the test names it). The block holds no wall-clock or provenance field
// (those are beside it: wall_time_s, real_time_factor, build, source; checked below). It is
// dumped by nlohmann::json (keys sorted, doubles in round-trip form) and hashed by sha256sum.
// Like the telemetry pin, the hashes are of the Release (GCC) build; a sanitizer build (clang)
// may round differently, so it skips. Two worlds end less than 1.5 s after a peak: free-swing
// (beta peak at 9.742 s of 10 s) and hover-paper-literal (alpha, beta and swing peaks at
// 29.99 s, 29.17 s, 29.99 s of 30 s). At 2daaa67 their "1 s after the peak" values were the 0.0
// of a metric that never happened; since metrics that never happened are null, their pins are
// the new ones, and replacing exactly those nulls (free-swing: beta_1s_after_peak_rad;
// hover-paper-literal: alpha_, beta_, swing_1s_after_peak_rad) by 0.0 gives back the 2daaa67
// hashes 4540fd08... and 813f9df6... (checked with Python's json.dumps(sort_keys=True,
// separators=(',', ':')), which reproduces every other pin): nothing else changed.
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
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "CliTestSupport.hpp"

namespace slungsim::testing {
namespace {

/// World name -> SHA-256 of its summary's metrics block (see the file comment).
const std::map<std::string, std::string>& pinnedMetrics() {
  static const std::map<std::string, std::string> pins = {
      {"abrupt-stop", "31a78d12fb0d598fa5514767310fce604418678511502690dc9afe41d6246b3b"},
      {"abrupt-stop-no-feedback",
       "be99819d449a231dec82d758630681579edf266a19af2836c9919521fbf73690"},
      {"crosswind-hover", "fbdb98fdc7cd467c8f432669fa156828be36fa5c42767e0668f1c65a5ff9f126"},
      {"drag-study", "cdbc3e8dcc09f03ec44d86e3ce2ff77318fd1a9cf2407dfc4e9897b1d37e6fc7"},
      {"forward", "3bf64cdc160179ba96c7489a30f25219d30c6cab48080971ffe764043f6c9a23"},
      {"free-swing", "8a260e60763cadf8c5d6348324827379b60cd008bc657cd28cd90f1dd4f88ef3"},
      {"hover", "dab0d2a46e29a2e324d14cd0b96b20c00e32af2669174669d698f13c37d85dae"},
      {"hover-paper-literal", "04ee704e871860cd582f9a2ce9024cd12bf19d3084f95647830f006197f1acce"},
      {"long-cable-abrupt-stop",
       "b4cd845f7ec6f3d4e737cb6f8f35dacbe40e83591846875498cb5a553a6a5f6d"},
      {"long-cable-abrupt-stop-no-feedback",
       "34faed38338c92bf35ff4f40aab617058f99c703b28ae5939d6ab760c061e022"},
      {"outdoor-sawtooth", "8d0632e574f3854bf9aa8090a9aaa2fe56f7e6d89e52173af1b85f62756f617b"},
      {"outdoor-sawtooth-no-feedback",
       "a0d57ed8ea5dcc5a4e3813d0a555dc2a38b05170fe8107174aa0a425e9003250"},
      {"slack-cable-liftoff", "75ccee44cbcf7be77a1722e38626d27272f588a66dde8e4931f8e06101a993d8"},
      {"x-frame-hover", "f2d4b69b96c2598edd27166a7f00d71f9ad10f1d399aff9ff9b55241488b7f9e"},
  };
  return pins;
}

/// The shipped worlds, by name (worlds/*.yaml).
std::set<std::string> shippedWorldNames() {
  std::set<std::string> names;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(SLUNGSIM_SOURCE_DIR) + "/worlds")) {
    if (e.path().extension() == ".yaml") names.insert(e.path().stem().string());
  }
  return names;
}

TEST(PinnedSummary, EveryShippedWorldWritesTheMetricsItWroteBefore) {
  if (kSanitizerBuild) GTEST_SKIP() << "pinned for the Release build (see the file comment)";
  TempDir root("pinned-summary");
  const std::set<std::string> worlds = shippedWorldNames();
  for (const auto& [name, unused] : pinnedMetrics()) {
    EXPECT_EQ(worlds.count(name), 1u) << "a pin for " << name << ", which is no shipped world";
  }
  for (const std::string& name : worlds) {
    const std::filesystem::path out = root.path / name;
    const CliResult r = runCli("run " + world(name) + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.output;
    const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
    const nlohmann::json& metrics = summary.at("metrics");
    for (const char* outside : {"wall_time_s", "real_time_factor", "build", "source"}) {
      EXPECT_FALSE(metrics.contains(outside)) << name << ": " << outside << " in the metrics";
    }
    const std::filesystem::path dumped = out / "metrics.json";
    std::ofstream(dumped) << metrics.dump();
    const CliResult hash = runShell("sha256sum '" + dumped.string() + "'");
    ASSERT_EQ(hash.exit_code, 0) << hash.output;
    const auto pin = pinnedMetrics().find(name);
    if (pin == pinnedMetrics().end()) {
      ADD_FAILURE() << name << " has no pin; its metrics hash is " << hash.output.substr(0, 64);
      continue;
    }
    EXPECT_EQ(hash.output.substr(0, 64), pin->second) << name << " changed its summary metrics:\n"
                                                      << metrics.dump(1);
  }
}

}  // namespace
}  // namespace slungsim::testing
