// FlightLog reads a run folder back: the run is written here with the engine's own CSV writer
// (appendCsvRow) and a summary with a "scene" block, and the samples read back are checked
// against the pose, hinge and rotor speeds computed here from first principles.

#include "render/FlightLog.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>

#include "FlightLogErrors.hpp"
#include "RenderTestUtil.hpp"
#include "engine/Telemetry.hpp"
#include "engine/TelemetryReader.hpp"
#include "render/FlightReplay.hpp"
#include "render/FrameTimes.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

constexpr double kHingeOffset_m = 0.05, kKf = 2.0e-6;

/// A summary saying `status` at `simulated_s` (the last row's t: the reader checks it).
std::string summaryText(const std::string& status, double simulated_s) {
  return R"json({"scenario": "unit-run", "status": ")json" + status +
         R"json(", "duration_requested_s": 1.0, "simulated_time_s": )json" +
         formatNumber(simulated_s) + R"json(,
    "rates": {"physics_hz": 1000, "log_hz": 10},
    "scene": {"rod_length_m": 0.3, "arm_length_m": 0.2, "hinge_offset_m": 0.05,
              "bob_radius_m": 0.04, "thrust_coefficient_N_s2": 2e-06,
              "rotor_spin_directions": [-1, -1, 1, 1], "reference_yaw_rad": 0.25,
              "controller_label": "pid-cascade (soft)"}})json";
}

SimSample rowSample(int k) {
  SimSample s;
  s.t_s = 0.1 * k;
  s.body.vehicles.front().p_W = Eigen::Vector3d(1.0 + k, -0.5 * k, 2.0);
  s.body.vehicles.front().v_W = Eigen::Vector3d(10.0, -5.0, 0.0);
  s.vehicles.front().roll_rad = 0.1;
  s.vehicles.front().pitch_rad = -0.2 + 0.01 * k;
  s.vehicles.front().yaw_rad = 0.3;
  s.vehicles.front().alpha_rad = 0.05 * k;
  s.vehicles.front().beta_rad = -0.01 * k;
  s.body.p_mass_W = s.body.vehicles.front().p_W + Eigen::Vector3d(0.1, 0.0, -0.28);
  s.vehicles.front().rotor_thrust_N = {1.0, 2.0, 0.0,
                                       -0.5};  // a negative force is drawn as a stopped rotor
  s.vehicles.front().reference.p_W = Eigen::Vector3d(0.5 * k, 0.0, 2.0);
  s.aero.vehicles.front().wind_W = Eigen::Vector3d(-16.0, 0.0, 0.0);
  return s;
}

/// A run folder with `rows` rows of rowSample(k), its summary saying `status` at the last row.
void writeRun(const fs::path& dir, int rows, const std::string& status = "completed") {
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << summaryText(status, rows > 0 ? 0.1 * (rows - 1) : 0.0);
  std::string csv;
  appendCsvHeader(csv);
  for (int k = 0; k < rows; ++k) appendCsvRow(csv, rowSample(k));
  std::ofstream(dir / "telemetry.csv", std::ios::binary) << csv;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FlightLogTest, RowsBecomeTheSamplesThatWereLogged) {
  test::TempDir dir("log_roundtrip");
  writeRun(dir.path, 11);
  const FlightLog log(dir.path.string());
  EXPECT_EQ(log.rows(), 11);
  EXPECT_DOUBLE_EQ(log.logRate_hz(), 10.0);
  EXPECT_EQ(log.scene().scenario_name, "unit-run");
  EXPECT_EQ(log.scene().controller_name, "pid-cascade (soft)");
  EXPECT_DOUBLE_EQ(log.scene().rod_length_m, 0.3);
  EXPECT_DOUBLE_EQ(log.scene().mass_radius_m, 0.04);
  int seen = 0;
  log.forEachSample([&](std::int64_t i, const SimSample& s) {
    const SimSample want = rowSample(static_cast<int>(i));
    EXPECT_DOUBLE_EQ(s.t_s, want.t_s);
    EXPECT_EQ(s.body.vehicles.front().p_W, want.body.vehicles.front().p_W);
    EXPECT_EQ(s.body.p_mass_W, want.body.p_mass_W);
    // ZYX: R = Rz(yaw) Ry(pitch) Rx(roll), written out.
    const double cr = std::cos(want.vehicles.front().roll_rad),
                 sr = std::sin(want.vehicles.front().roll_rad);
    const double cp = std::cos(want.vehicles.front().pitch_rad),
                 sp = std::sin(want.vehicles.front().pitch_rad);
    const double cy = std::cos(want.vehicles.front().yaw_rad),
                 sy = std::sin(want.vehicles.front().yaw_rad);
    Eigen::Matrix3d R;
    R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
        -sp, cp * sr, cp * cr;
    EXPECT_LT((s.vehicles.front().q_WB.toRotationMatrix() - R).norm(), 1e-12);
    // The hinge sits hinge_offset below the CoM along body -z.
    const Eigen::Vector3d hinge = want.body.vehicles.front().p_W - kHingeOffset_m * R.col(2);
    EXPECT_LT((s.body.vehicles.front().p_attachment_W - hinge).norm(), 1e-12);
    // Rotor speed = spin * sqrt(f / k); a negative force is a stopped rotor.
    EXPECT_NEAR(s.vehicles.front().rotor_speed_rad_s[0], -std::sqrt(1.0 / kKf), 1e-9);
    EXPECT_NEAR(s.vehicles.front().rotor_speed_rad_s[1], -std::sqrt(2.0 / kKf), 1e-9);
    EXPECT_EQ(s.vehicles.front().rotor_speed_rad_s[2], 0.0);
    EXPECT_EQ(s.vehicles.front().rotor_speed_rad_s[3], 0.0);
    EXPECT_EQ(s.aero.vehicles.front().wind_W, want.aero.vehicles.front().wind_W);
    EXPECT_EQ(s.vehicles.front().reference.p_W, want.vehicles.front().reference.p_W);
    EXPECT_DOUBLE_EQ(s.vehicles.front().reference.yaw_rad, 0.25);
    EXPECT_DOUBLE_EQ(s.vehicles.front().alpha_rad, want.vehicles.front().alpha_rad);
    EXPECT_DOUBLE_EQ(s.vehicles.front().beta_rad, want.vehicles.front().beta_rad);
    ++seen;
    return true;
  });
  EXPECT_EQ(seen, 11);
}

TEST(FlightLogTest, ReferencePathAndFlightExtentComeFromTheRows) {
  test::TempDir dir("log_extent");
  writeRun(dir.path, 11);  // t = 0..1 s, the requested duration
  const FlightLog log(dir.path.string());
  const SceneInfo& scene = log.scene();
  // 20 points per second of the duration (+1), interpolated: x_ref = 5 t.
  ASSERT_EQ(scene.reference_path_W.size(), 21u);
  for (std::size_t i = 0; i < 21; ++i) {
    EXPECT_NEAR(scene.reference_path_W[i].x(), 5.0 * 0.05 * i, 1e-9) << i;
  }
  ASSERT_TRUE(scene.has_flight_extent);
  EXPECT_DOUBLE_EQ(scene.flight_lo_W.x(), 1.0);
  EXPECT_DOUBLE_EQ(scene.flight_hi_W.x(), 11.1);  // the mass at the last row
  EXPECT_DOUBLE_EQ(scene.flight_lo_W.y(), -5.0);
  EXPECT_DOUBLE_EQ(scene.flight_lo_W.z(), 2.0 - 0.28);
}

using test::expectMentions;
using test::openError;

TEST(FlightLogTest, BadRunFoldersAreErrorsNamingTheFileAndTheColumn) {
  test::TempDir dir("log_errors");
  expectMentions(openError(dir.path / "missing"), {"missing", "no such folder"});

  const fs::path run = dir.path / "run";
  writeRun(run, 5);
  fs::remove(run / "summary.json");
  expectMentions(openError(run), {"summary.json", "no such file"});

  writeRun(run, 5);
  std::ofstream(run / "summary.json") << R"({"scenario": "x", "status": "completed")";
  expectMentions(openError(run), {"summary.json", "not valid JSON"});

  std::ofstream(run / "summary.json") << R"({"scenario": "x", "status": "completed",
      "duration_requested_s": 1, "rates": {"log_hz": 10}})";
  expectMentions(openError(run), {"summary.json", "'scene'"});

  writeRun(run, 5);
  fs::remove(run / "telemetry.csv");
  expectMentions(openError(run), {"telemetry.csv", "no such file"});

  writeRun(run, 5);
  std::string csv = slurp(run / "telemetry.csv");
  csv.replace(csv.find("mass_x"), 6, "mass_q");
  std::ofstream(run / "telemetry.csv", std::ios::binary) << csv;
  expectMentions(openError(run), {"telemetry.csv", "missing column 'mass_x'"});

  writeRun(run, 5);
  csv = slurp(run / "telemetry.csv");
  std::ofstream(run / "telemetry.csv", std::ios::binary) << csv.substr(0, csv.size() - 40);
  expectMentions(openError(run), {"telemetry.csv:6", "truncated"});

  csv = slurp(run / "telemetry.csv");
  const std::size_t cut = csv.rfind('\n', csv.size() - 2) + 1;  // the last complete line
  std::ofstream(run / "telemetry.csv", std::ios::binary)
      << csv.substr(0, cut) + csv.substr(cut, 30) + "\n";
  expectMentions(openError(run), {"telemetry.csv:", "truncated row", "fields"});

  writeRun(run, 5);
  csv = slurp(run / "telemetry.csv");
  csv.replace(csv.find('\n') + 1, 1, "x");  // the first row's t
  std::ofstream(run / "telemetry.csv", std::ios::binary) << csv;
  expectMentions(openError(run), {"telemetry.csv:2", "column 't'", "expected a number"});

  writeRun(run, 0);
  expectMentions(openError(run), {"telemetry.csv", "no rows"});
}

TEST(FlightLogTest, NonFiniteNumbersOfADivergedRunAreReadAndLeftOut) {
  // GIVEN a run that diverged at 0.1 s: its last row holds NaN (x) and Inf (vx)
  test::TempDir dir("log_nan");
  writeRun(dir.path, 2, "diverged");
  std::string csv;
  appendCsvHeader(csv);
  SimSample s = rowSample(1);
  s.body.vehicles.front().p_W.x() = NAN;
  s.body.vehicles.front().v_W.x() = INFINITY;
  appendCsvRow(csv, rowSample(0));
  appendCsvRow(csv, s);
  std::ofstream(dir.path / "telemetry.csv", std::ios::binary) << csv;
  // THEN the reader FlightLog reads through gives them back as written
  const std::string path = (dir.path / "telemetry.csv").string();
  TelemetryReader reader(path, runFactsBeside(path));
  std::vector<double> v;
  ASSERT_TRUE(reader.next(v));
  EXPECT_TRUE(reader.rowFinite());
  ASSERT_TRUE(reader.next(v));
  EXPECT_FALSE(reader.rowFinite());
  EXPECT_TRUE(std::isnan(v[*reader.find("x")]));
  EXPECT_EQ(v[*reader.find("vx")], INFINITY);
  EXPECT_EQ(v[*reader.find("y")], -0.5) << "the finite cells of that row as written";
  EXPECT_FALSE(reader.next(v));
  // ... and the log renders the rows before them
  const FlightLog log(dir.path.string());
  EXPECT_EQ(log.rows(), 1);
  EXPECT_EQ(log.nonFiniteRows(), 1);
  EXPECT_DOUBLE_EQ(log.nonFiniteFrom_s(), 0.1);
  int seen = 0;
  log.forEachSample([&](std::int64_t, const SimSample& sample) {
    EXPECT_TRUE(sample.body.vehicles.front().p_W.allFinite());
    return ++seen > 0;
  });
  EXPECT_EQ(seen, 1);
  EXPECT_DOUBLE_EQ(log.scene().flight_lo_W.x(), 1.0) << "the NaN row is left out of the extent";
  EXPECT_DOUBLE_EQ(log.scene().flight_hi_W.x(), 1.1) << "the mass of row 0";
  // ... while the same rows under a completed run are an error at the NaN
  writeRun(dir.path / "completed", 2);
  std::ofstream(dir.path / "completed" / "telemetry.csv", std::ios::binary) << csv;
  expectMentions(openError(dir.path / "completed"),
                 {"telemetry.csv:3:", "column 'x': 'nan' is not finite"});
}

TEST(FlightReplayTest, OneFrameAtTheRowNearestEachFrameTimePlusTheLastRow) {
  // A 100 Hz log at 25 fps: one frame every 4 rows.
  EXPECT_EQ(replayFrameCount(101, 100.0, 25.0), 26);  // rows 0, 4, ..., 100
  EXPECT_EQ(replayFrameCount(102, 100.0, 25.0), 27);  // ... and row 101
  EXPECT_EQ(replayFrameCount(1, 100.0, 25.0), 1);
  EXPECT_EQ(replayFrameCount(0, 100.0, 25.0), 0);
  EXPECT_EQ(replayFrameCount(7, 100.0, 100.0), 7);
  // 30 fps from 100 Hz (not a divisor): frame k at row round(10 k / 3) = 0, 3, 7, 10, ..., and
  // 1 s (rows 0..100) gives frames 0..30, frame 30 at row 100 exactly.
  EXPECT_EQ(frameStep(1, 100.0, 30.0), 3);
  EXPECT_EQ(frameStep(2, 100.0, 30.0), 7);
  EXPECT_EQ(frameStep(3, 100.0, 30.0), 10);
  EXPECT_EQ(replayFrameCount(101, 100.0, 30.0), 31);
  // 60 fps from 1000 Hz: round(50 k / 3) = 0, 17, 33, 50, ...
  EXPECT_EQ(frameStep(1, 1000.0, 60.0), 17);
  EXPECT_EQ(frameStep(2, 1000.0, 60.0), 33);
  EXPECT_EQ(frameStep(3, 1000.0, 60.0), 50);
  EXPECT_EQ(frameCount(20000, 1000.0, 60.0), 1201);  // 20 s: 0 .. 1200
  EXPECT_EQ(frameCount(20001, 1000.0, 60.0), 1202);  // one tick more: the final state too
  EXPECT_THROW(replayFrameCount(7, 100.0, 0.0), std::invalid_argument);
  EXPECT_THROW(replayFrameCount(7, 100.0, 120.0), std::invalid_argument);  // above the log rate
}

}  // namespace
}  // namespace slungsim
