// render --from for the payload kinds and the ground, end to end through the binary: a chain
// and a slack cable over a ground replay to the frames the live render gave (within the grey
// levels the rebuilt attitude costs, as for the rod in ReplayCliTest; the cable is checked to be
// slack, its load on the ground and the contact ring drawn), and a chain run whose
// telemetry has lost a link column is bad input naming the file and the column, with nothing
// written.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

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
void expectReplayEqualsLive(const fs::path& dir, const fs::path& world,
                            const std::string& extra = "") {
  const fs::path live = dir / "live", replay = dir / "replay";
  const CliResult a = runCli("render " + shellQuoted(world) + " --out " + shellQuoted(live) +
                             kSmall + "--fps 100 --frames --no-video" + extra);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const CliResult b =
      runCli("render --from " + shellQuoted(live) + " --out " + shellQuoted(replay) + kSmall +
             "--fps 100 --frames --no-video" + extra);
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

/// Pixels of the contact ring's white (every channel >= 235: kContact is 250 grey) in the middle
/// of a 320x180 chase frame, between the HUD's boxes, where the load is.
/// White pixels (the contact ring's colour; nothing else in a frame without the HUD is this
/// white) anywhere in the frame: the cameras frame the load wherever it is (CameraRig.hpp).
int ringPixels(const fs::path& png) {
  const slungsim::Image img = slungsim::readPng(png.string());
  int n = 0;
  for (int y = 0; y < img.height_px; ++y) {
    for (int x = 0; x < img.width_px; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      n += std::min({p[0], p[1], p[2]}) >= 235 ? 1 : 0;
    }
  }
  return n;
}

/// The column `name` of a telemetry CSV, every row.
std::vector<double> column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  int index = -1;
  for (int i = 0; std::getline(header, cell, ','); ++i) index = cell == name ? i : index;
  std::vector<double> values;
  if (index < 0) return values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int i = 0; i <= index; ++i) std::getline(row, cell, ',');
    values.push_back(std::stod(cell));
  }
  return values;
}

TEST(ReplayPayloadCliTest, ASlackCableOverTheGroundReplaysToTheLiveFrames) {
  TempDir tmp("replay-cable");
  // The load starts 0.5 m short of the cable's length, 0.1 m above a ground 1.1 m down.
  const fs::path world = writeWorld(tmp.path, "{kind: cable, length_m: 1.5, mass_kg: 0.1}",
                                    "ground: {enabled: true, height_m: 0.9}\n");
  std::string yaml = readFile(world);
  yaml.replace(yaml.find("initial: {"), 10, "initial: {load_distance_m: 1.0, ");
  std::ofstream(world) << yaml;
  expectReplayEqualsLive(tmp.path, world, " --no-hud");  // white text would read as a ring
  const auto summary = nlohmann::json::parse(readFile(tmp.path / "live" / "summary.json"));
  EXPECT_DOUBLE_EQ(summary["scene"]["cable_length_m"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(summary["scene"]["ground_height_m"].get<double>(), 0.9);
  // The case is the one named: the cable is slack all along (no pull, attachment to load short
  // of 1.5 m), and the load lands and stays on the ground: it falls the 0.09 m to its contact
  // radius (0.01 m for a point load) in sqrt(2 0.09 / 9.81) = 0.135 s, so from t = 0.3 s it
  // rests at 0.91 m (within 5 mm: the contact's slop and the vehicle's pull are far smaller).
  const std::string csv = readFile(tmp.path / "live" / "telemetry.csv");
  const std::vector<double> t = column(csv, "t"), tension = column(csv, "tension"),
                            distance = column(csv, "cable_distance"),
                            load_z = column(csv, "mass_z");
  ASSERT_EQ(t.size(), 61u);
  ASSERT_EQ(tension.size(), t.size());
  ASSERT_EQ(distance.size(), t.size());
  ASSERT_EQ(load_z.size(), t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(tension[i], 0.0) << "t = " << t[i];
    EXPECT_LT(distance[i], 1.5 - 0.1) << "t = " << t[i];
    if (t[i] >= 0.3) {
      EXPECT_NEAR(load_z[i], 0.91, 0.005) << "t = " << t[i];
    }
  }
  // AND both renders draw the contact ring once the load is down and not before: no ring white
  // at t = 0 (the load 0.1 m up), ring white at 0.3 s and 0.6 s, live and replayed.
  for (const char* run : {"live", "replay"}) {
    const fs::path frames = tmp.path / run / "frames";
    EXPECT_EQ(ringPixels(frames / frameName(0)), 0) << run << ": a ring before the load is down";
    for (int k : {30, 60}) {
      EXPECT_GE(ringPixels(frames / frameName(k)), 5) << run << ": no ring in " << frameName(k);
    }
  }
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
