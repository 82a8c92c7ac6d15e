// FlightLog and the payload kinds: a chain's link positions and a cable's tension go through
// the engine's own CSV writer (appendCsvRow with telemetryColumns(payload)) and come back
// exactly; summary.json's scene block says the kind, the link count, the cable's length and the
// ground; a summary without those keys (written before them) replays as a rod; a summary and a
// telemetry file that disagree are errors naming the file and the column.

#include <gtest/gtest.h>

#include <fstream>

#include "FlightLogErrors.hpp"
#include "RenderTestUtil.hpp"
#include "engine/Telemetry.hpp"
#include "render/FlightLog.hpp"
#include "render/Hud.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

/// summary.json with the base scene block plus `extra_scene` (JSON members, may be empty) and
/// `extra_top` (top-level members).
std::string summaryWith(const std::string& extra_scene, const std::string& extra_top = "") {
  return R"json({"scenario": "payload-run", "status": "completed", "duration_requested_s": 1.0,
    "rates": {"physics_hz": 1000, "log_hz": 10},)json" +
         extra_top + R"json(
    "scene": {"rod_length_m": 0.2, "arm_length_m": 0.16, "hinge_offset_m": 0.0,
              "bob_radius_m": 0.0, "thrust_coefficient_N_s2": 1.5e-06,
              "rotor_spin_directions": [-1, -1, 1, 1], "reference_yaw_rad": 0.0,
              "controller_label": "sliding-mode")json" +
         (extra_scene.empty() ? "" : ", " + extra_scene) + "}}";
}

PayloadParams chainPayload(int n) {
  PayloadParams p;
  p.kind = PayloadKind::Chain;
  p.chain.assign(static_cast<std::size_t>(n), ChainLink{0.5, 0.005, 0.0});
  return p;
}

/// Row k of a chain of n links swinging in a bent shape (every joint off the straight line).
SimSample chainSample(int k, int n) {
  SimSample s = test::makeSample(0.1 * k, {0.3 * k, -0.1 * k, 4.0}, 0.0);
  s.body.vehicles.front().p_attachment_W = s.body.vehicles.front().p_W;  // hinge offset 0
  s.body.links.resize(static_cast<std::size_t>(n));
  Eigen::Vector3d top = s.body.vehicles.front().p_attachment_W;
  for (int i = 0; i < n; ++i) {
    const double a = 0.1 * k + 0.37 * i + 1.0 / 3.0;  // not round numbers: exact digits matter
    const Eigen::Vector3d end =
        top + 0.5 * Eigen::Vector3d(std::sin(a), 0.2 * std::cos(3 * a), -std::cos(a)).normalized();
    s.body.links[i].p_end_W = end;
    top = end;
  }
  s.body.p_mass_W = top;
  return s;
}

/// The run folder; the summary gets simulated_time_s = the last row's t (the reader checks that
/// the rows reach it).
void writeFiles(const fs::path& dir, const std::string& summary, const std::string& csv) {
  fs::create_directories(dir);
  const std::size_t last = csv.rfind('\n', csv.size() - 2) + 1;
  const std::string end_s =
      csv.find('\n') + 1 == csv.size() ? "0" : csv.substr(last, csv.find(',', last) - last);
  std::ofstream(dir / "summary.json")
      << "{\"simulated_time_s\": " + end_s + ", " + summary.substr(1);
  std::ofstream(dir / "telemetry.csv", std::ios::binary) << csv;
}

std::string chainCsv(int n, int rows, const std::vector<TelemetryColumn>& columns) {
  std::string csv;
  appendCsvHeader(csv, columns);
  for (int k = 0; k < rows; ++k) appendCsvRow(csv, chainSample(k, n), columns);
  return csv;
}

using test::expectMentions;
using test::openError;

TEST(FlightLogPayloadTest, AChainsLinkPositionsComeBackExactly) {
  test::TempDir dir("chain_roundtrip");
  constexpr int kLinks = 6, kRows = 11;
  writeFiles(dir.path,
             summaryWith(R"("payload_kind": "chain", "payload_links": 6, "payload_length_m": 3.0)"),
             chainCsv(kLinks, kRows, telemetryColumns(chainPayload(kLinks))));
  const FlightLog log(dir.path.string());
  EXPECT_EQ(log.scene().payload_kind, PayloadKind::Chain);
  EXPECT_EQ(log.scene().payload_links, kLinks);
  EXPECT_DOUBLE_EQ(log.scene().rod_length_m, 3.0) << "the cameras frame the whole chain";
  int seen = 0;
  log.forEachSample([&](std::int64_t i, const SimSample& s) {
    const SimSample want = chainSample(static_cast<int>(i), kLinks);
    EXPECT_EQ(s.body.vehicles.front().p_attachment_W, want.body.vehicles.front().p_attachment_W);
    EXPECT_EQ(s.body.p_mass_W, want.body.p_mass_W);
    EXPECT_EQ(s.body.links.size(), static_cast<std::size_t>(kLinks));
    for (int k = 0; k < kLinks && k < static_cast<int>(s.body.links.size()); ++k) {
      EXPECT_EQ(s.body.links[k].p_end_W, want.body.links[k].p_end_W)
          << "row " << i << " link " << k + 1;
      const Eigen::Vector3d top =
          k == 0 ? want.body.vehicles.front().p_attachment_W : want.body.links[k - 1].p_end_W;
      EXPECT_EQ(s.body.links[k].p_top_W, top);
      EXPECT_NEAR(s.body.links[k].length_m, 0.5, 1e-12);
    }
    ++seen;
    return true;
  });
  EXPECT_EQ(seen, kRows);
  // The extent holds every joint (the middle of the chain swings out beyond the load).
  double joint_hi_x = -1e300;
  for (int k = 0; k < kRows; ++k) {
    for (const LinkKinematics& l : chainSample(k, kLinks).body.links) {
      joint_hi_x = std::max(joint_hi_x, l.p_end_W.x());
    }
  }
  EXPECT_GE(log.scene().flight_hi_W.x(), joint_hi_x);
}

TEST(FlightLogPayloadTest, ACablesTensionAndLengthComeBack) {
  test::TempDir dir("cable_roundtrip");
  PayloadParams p;
  p.kind = PayloadKind::Cable;
  const auto columns = telemetryColumns(p);
  std::string csv;
  appendCsvHeader(csv, columns);
  for (int k = 0; k < 4; ++k) {
    SimSample s = test::makeSample(0.1 * k, {0, 0, 3}, 0.1, k < 2 ? 1.5 : 1.2);
    s.vehicles.front().line_tension_N = k < 2 ? 1.0 / 3.0 + k : 0.0;
    s.body.links[0].length_m = (s.body.p_mass_W - s.body.vehicles.front().p_attachment_W).norm();
    appendCsvRow(csv, s, columns);
  }
  writeFiles(dir.path,
             summaryWith(R"("payload_kind": "cable", "payload_links": 1, "cable_length_m": 1.5)"),
             csv);
  const FlightLog log(dir.path.string());
  EXPECT_EQ(log.scene().payload_kind, PayloadKind::Cable);
  EXPECT_DOUBLE_EQ(log.scene().cable_length_m, 1.5);
  std::vector<std::string> hud;
  log.forEachSample([&](std::int64_t i, const SimSample& s) {
    EXPECT_DOUBLE_EQ(s.vehicles.front().line_tension_N, i < 2 ? 1.0 / 3.0 + i : 0.0);
    EXPECT_NEAR(s.body.links[0].length_m, i < 2 ? 1.5 : 1.2, 1e-12);
    hud.push_back(Hud::payloadLines(s, log.scene()).back());
    return true;
  });
  ASSERT_EQ(hud.size(), 4u);
  EXPECT_EQ(hud[0], "tension 0.33 N");
  EXPECT_EQ(hud[1], "tension 1.33 N");
  EXPECT_NE(hud[2].find("slack"), std::string::npos) << hud[2];
}

TEST(FlightLogPayloadTest, ASummaryWithoutTheNewKeysReplaysAsARodWithoutAGround) {
  test::TempDir dir("old_summary");
  std::string csv;
  appendCsvHeader(csv);
  for (int k = 0; k < 3; ++k) appendCsvRow(csv, test::makeSample(0.1 * k, {0, 0, 2}, 0.2));
  writeFiles(dir.path, summaryWith(""), csv);
  const FlightLog log(dir.path.string());
  EXPECT_EQ(log.scene().payload_kind, PayloadKind::Rod);
  EXPECT_EQ(log.scene().payload_links, 1);
  EXPECT_DOUBLE_EQ(log.scene().rod_length_m, 0.2);
  EXPECT_FALSE(log.scene().ground_enabled);
  log.forEachSample([&](std::int64_t, const SimSample& s) {
    EXPECT_EQ(s.body.links.size(), 1u);
    EXPECT_DOUBLE_EQ(s.body.links[0].length_m, 0.2);
    EXPECT_EQ(s.body.links[0].p_end_W, s.body.p_mass_W);
    EXPECT_TRUE(Hud::payloadLines(s, log.scene()).empty());
    return true;
  });
  // A summary from between the ground and these keys: the height from its "ground" block.
  writeFiles(dir.path, summaryWith("", R"("ground": {"height_m": -1.25, "touchdowns": 0},)"), csv);
  const FlightLog grounded(dir.path.string());
  EXPECT_TRUE(grounded.scene().ground_enabled);
  EXPECT_DOUBLE_EQ(grounded.scene().ground_height_m, -1.25);
  EXPECT_DOUBLE_EQ(grounded.scene().load_contact_radius_m, 0.01) << "a point mass's 1 cm";
  // and from the scene block, with the contact radii
  writeFiles(dir.path, summaryWith(R"("payload_kind": "rod", "ground_height_m": 0.5,
                            "vehicle_contact_radius_m": 0.07, "load_contact_radius_m": 0.03)"),
             csv);
  const FlightLog scene_ground(dir.path.string());
  EXPECT_DOUBLE_EQ(scene_ground.scene().ground_height_m, 0.5);
  EXPECT_DOUBLE_EQ(scene_ground.scene().vehicle_contact_radius_m, 0.07);
  EXPECT_DOUBLE_EQ(scene_ground.scene().load_contact_radius_m, 0.03);
}

TEST(FlightLogPayloadTest, InconsistentSummaryAndTelemetryAreErrorsNamingFileAndColumn) {
  test::TempDir dir("payload_errors");
  const std::string chain6 =
      summaryWith(R"("payload_kind": "chain", "payload_links": 6, "payload_length_m": 3.0)");
  // A chain summary over a rod's telemetry: no link columns.
  std::string rod_csv;
  appendCsvHeader(rod_csv);
  appendCsvRow(rod_csv, test::makeSample(0.0, {0, 0, 2}, 0.2));
  writeFiles(dir.path, chain6, rod_csv);
  expectMentions(openError(dir.path),
                 {"telemetry.csv", "missing column 'link1_x'", "chain", "6 links"});
  // Fewer links logged than the summary says.
  writeFiles(dir.path, chain6, chainCsv(4, 2, telemetryColumns(chainPayload(4))));
  expectMentions(openError(dir.path), {"telemetry.csv", "missing column 'link5_x'"});
  // A cable summary over telemetry without the tension.
  writeFiles(dir.path, summaryWith(R"("payload_kind": "cable", "cable_length_m": 1.5)"), rod_csv);
  expectMentions(openError(dir.path), {"telemetry.csv", "missing column 'tension'"});
  // Bad keys.
  writeFiles(dir.path, summaryWith(R"("payload_kind": "rope")"), rod_csv);
  expectMentions(openError(dir.path), {"summary.json", "'scene.payload_kind'", "rope"});
  writeFiles(dir.path, summaryWith(R"("payload_kind": "chain")"), rod_csv);
  expectMentions(openError(dir.path), {"summary.json", "missing key 'scene.payload_links'"});
  writeFiles(dir.path, summaryWith(R"("payload_kind": "chain", "payload_links": 2.5)"), rod_csv);
  expectMentions(openError(dir.path), {"summary.json", "'scene.payload_links'", "whole number"});
  writeFiles(dir.path, summaryWith(R"("payload_kind": "rod", "payload_links": 3)"), rod_csv);
  expectMentions(openError(dir.path), {"summary.json", "'scene.payload_links'", "1 for kind rod"});
  writeFiles(dir.path, summaryWith(R"("payload_kind": "cable")"), rod_csv);
  expectMentions(openError(dir.path), {"summary.json", "missing key 'scene.cable_length_m'"});
  writeFiles(dir.path, summaryWith(R"("payload_kind": "cable", "cable_length_m": -1)"), rod_csv);
  expectMentions(openError(dir.path), {"summary.json", "'scene.cable_length_m'", "> 0"});
  writeFiles(dir.path, summaryWith(R"("ground_height_m": "low")"), rod_csv);
  expectMentions(openError(dir.path), {"summary.json", "'scene.ground_height_m'", "number"});
}

TEST(HudPayloadTest, PanelNamesTheKindAndShowsTheCablesTension) {
  SceneInfo scene = test::makeScene();
  SimSample s = test::makeSample(1.0, {0, 0, 2}, 0.1, 1.5);
  EXPECT_EQ(Hud::panelLines(s, scene).size(), 7u) << "the rod's panel as it was";
  scene.payload_kind = PayloadKind::Chain;
  scene.payload_links = 6;
  auto lines = Hud::panelLines(s, scene);
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(lines[7], "chain x6");
  scene.payload_kind = PayloadKind::Cable;
  scene.payload_links = 1;
  scene.cable_length_m = 1.5;
  s.vehicles.front().line_tension_N = 1.234;
  lines = Hud::panelLines(s, scene);
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[7], "cable x1");
  EXPECT_EQ(lines[8], "tension 1.23 N");
  scene.cable_length_m = 1.6;  // the load 10 cm closer than the cable is long
  s.vehicles.front().line_tension_N = 0.0;
  lines = Hud::panelLines(s, scene);
  EXPECT_NE(lines[8].find("slack"), std::string::npos) << lines[8];
  EXPECT_EQ(lines[8].find("N"), std::string::npos) << lines[8];
}

}  // namespace
}  // namespace slungsim
