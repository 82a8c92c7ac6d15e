// render --from for the payload kinds and the ground, end to end through the binary: a chain
// and a slack cable over a ground replay to the frames the live render gave (within the grey
// levels the rebuilt attitude costs, as for the rod in ReplayCliTest), and a chain run whose
// telemetry has lost a link column is bad input naming the file and the column, with nothing
// written.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/CliTestSupport.hpp"
#include "render/PngReader.hpp"

namespace {

namespace fs = std::filesystem;
using slungsim::testing::CliResult;
using slungsim::testing::frameName;
using slungsim::testing::readFile;
using slungsim::testing::runCli;
using slungsim::testing::shellQuoted;
using slungsim::testing::TempDir;

constexpr int kTolerance = 3;
const std::string kSmall = " --width 320 --height 180 ";

/// A hover with this payload section (and optional extra top-level YAML), 0.6 s.
fs::path writeWorld(const fs::path& dir, const std::string& payload, const std::string& extra) {
  const fs::path file = dir / "world.yaml";
  std::ofstream(file) << "name: payload-replay\nduration_s: 0.6\n"
                         "rates: {physics_hz: 1000, control_hz: 250, log_hz: 100}\n"
                         "payload: "
                      << payload << "\ninitial: {position_m: [0, 0, 2]}\n"
                      << "reference: {kind: setpoint, position_m: [0, 0, 2]}\n"
                      << extra;
  return file;
}

/// Renders `world` live at the log rate and replays it; every frame pair within kTolerance.
void expectReplayEqualsLive(const fs::path& dir, const fs::path& world) {
  const fs::path live = dir / "live", replay = dir / "replay";
  const CliResult a = runCli("render " + shellQuoted(world) + " --out " + shellQuoted(live) +
                             kSmall + "--fps 100 --frames --no-video");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const CliResult b = runCli("render --from " + shellQuoted(live) + " --out " +
                             shellQuoted(replay) + kSmall + "--fps 100 --frames --no-video");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  for (int k = 0; k <= 60; k += 6) {
    const auto x = slungsim::readPng((live / "frames" / frameName(k)).string());
    const auto y = slungsim::readPng((replay / "frames" / frameName(k)).string());
    const auto d = slungsim::compareImages(x, y, kTolerance);
    EXPECT_EQ(d.pixels_over_tolerance, 0)
        << frameName(k) << ": max difference " << d.max_channel_diff;
  }
}

TEST(ReplayPayloadCliTest, AChainReplaysToTheLiveFrames) {
  TempDir tmp("replay-chain");
  const fs::path world = writeWorld(
      tmp.path, "{kind: chain, links: 4, length_m: 1.2, line_mass_kg: 0.02, mass_kg: 0.1}", "");
  expectReplayEqualsLive(tmp.path, world);
  const auto summary = nlohmann::json::parse(readFile(tmp.path / "live" / "summary.json"));
  EXPECT_EQ(summary["scene"]["payload_kind"], "chain");
  EXPECT_EQ(summary["scene"]["payload_links"], 4);
  EXPECT_DOUBLE_EQ(summary["scene"]["payload_length_m"].get<double>(), 1.2);
}

TEST(ReplayPayloadCliTest, ASlackCableOverTheGroundReplaysToTheLiveFrames) {
  TempDir tmp("replay-cable");
  // The load starts 0.5 m short of the cable's length, resting on a ground 1.1 m down.
  const fs::path world = writeWorld(tmp.path, "{kind: cable, length_m: 1.5, mass_kg: 0.1}",
                                    "ground: {enabled: true, height_m: 0.9}\n");
  std::string yaml = readFile(world);
  yaml.replace(yaml.find("initial: {"), 10, "initial: {load_distance_m: 1.0, ");
  std::ofstream(world) << yaml;
  expectReplayEqualsLive(tmp.path, world);
  const auto summary = nlohmann::json::parse(readFile(tmp.path / "live" / "summary.json"));
  EXPECT_DOUBLE_EQ(summary["scene"]["cable_length_m"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(summary["scene"]["ground_height_m"].get<double>(), 0.9);
}

TEST(ReplayPayloadCliTest, AChainRunWithoutItsLinkColumnsIsBadInputAndNothingIsWritten) {
  TempDir tmp("replay-chain-bad");
  const fs::path world = writeWorld(
      tmp.path, "{kind: chain, links: 3, length_m: 0.9, line_mass_kg: 0.02, mass_kg: 0.1}", "");
  const fs::path run = tmp.path / "run", out = tmp.path / "out";
  ASSERT_EQ(runCli("run " + shellQuoted(world) + " --out " + shellQuoted(run)).exit_code, 0);
  std::string csv = readFile(run / "telemetry.csv");
  csv.replace(csv.find("link2_y"), 7, "link2_q");
  std::ofstream(run / "telemetry.csv", std::ios::binary) << csv;
  const CliResult r = runCli("render --from " + shellQuoted(run) + " --out " + shellQuoted(out) +
                             kSmall + "--frames --no-video");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const char* w : {"telemetry.csv", "missing column 'link2_y'", "chain"}) {
    EXPECT_NE(r.output.find(w), std::string::npos) << w << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(out)) << r.output;
}

}  // namespace
