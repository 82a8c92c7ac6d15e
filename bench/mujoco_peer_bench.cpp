// The paper's rod world against an independent peer, side by side in one run: MuJoCo 2.2.2
// (Debian's libmujoco-dev, benchmark-only) stepping the same vehicle and rod with its Euler
// integrator, raw Bullet stepping of slungsim's model (the rod stepped directly with its
// speculative stop, and the world path with Bullet's joint limit it replaced), the full loop in
// process, and the `slungsim run abrupt-stop` CLI (start-up, loading, CSV and summary included).
// Rounds are interleaved so that every case sees the same machine load; medians are reported,
// and the two targets of the issue as ratios: CLI ns/tick <= 0.9 x MuJoCo's ns/step, full loop
// >= 0.95 x raw stepping (README, "Performance").

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <mujoco/mujoco.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/SlungPayload.hpp"
#include "engine/VehicleModel.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

extern char** environ;

namespace {

using namespace slungsim;
using Clock = std::chrono::steady_clock;

constexpr double kSimulated_s = 120.0;  // as the issue measured the CLI
constexpr int kRounds = 5;

Scenario abruptStop() {
  Scenario sc = ScenarioLoader::loadFile(std::string(SLUNGSIM_WORLDS_DIR) + "/abrupt-stop.yaml");
  sc.setup.sim.duration_s = kSimulated_s;
  return sc;
}

/// The same vehicle and rod in MJCF: a free body with the vehicle's mass and inertia, the rod a
/// body on a y hinge `hinge_offset_m` below it with the rod link's mass properties (the same
/// SlungPayload numbers Bullet gets) and the +-pi/4 stop as a joint range; no geoms, no contact.
std::string mjcf(const Scenario& sc) {
  const VehicleParams& v = sc.setup.vehicles.front().params;
  const PayloadParams& p = sc.setup.payload;
  const PayloadMassProperties rod = SlungPayload::massProperties(p);
  const double axial =
      std::max(rod.inertia_axial_kgm2, 1e-6 * rod.link_mass_kg * p.rod_length_m * p.rod_length_m);
  // MuJoCo asks A + B >= C of every inertia: a point mass (perpendicular inertia 0) gets the
  // axial floor about every axis, a rounding error against m l_c^2 of the hinge.
  const double perp = std::max(rod.inertia_perp_kgm2, axial);
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco><compiler angle=\"radian\"/>"
    << "<option timestep=\"" << 1.0 / sc.setup.sim.rates.physics_rate_hz
    << "\" integrator=\"Euler\" gravity=\"0 0 " << -sc.setup.sim.gravity_m_s2 << "\"/>"
    << "<worldbody><body name=\"vehicle\" pos=\"0 0 0\"><freejoint/>"
    << "<inertial pos=\"0 0 0\" mass=\"" << v.mass_kg << "\" diaginertia=\"" << v.inertia_B_kgm2.x()
    << " " << v.inertia_B_kgm2.y() << " " << v.inertia_B_kgm2.z()
    << "\"/><body name=\"rod\" pos=\"0 0 " << -p.hinge_offset_m << "\">"
    << "<joint name=\"alpha\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" range=\""
    << -p.alpha_limit_rad << " " << p.alpha_limit_rad << "\"/>"
    << "<inertial pos=\"0 0 " << -rod.com_distance_m << "\" mass=\"" << rod.link_mass_kg
    << "\" diaginertia=\"" << perp << " " << perp << " " << axial
    << "\"/></body></body></worldbody></mujoco>";
  return x.str();
}

struct MujocoPeer {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  explicit MujocoPeer(const Scenario& sc) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("slungsim-mujoco-" + std::to_string(getpid()) + ".xml");
    std::ofstream(file) << mjcf(sc);
    char error[1000] = "";
    model = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
    std::filesystem::remove(file);
    if (!model) throw std::runtime_error(std::string("MuJoCo: ") + error);
    data = mj_makeData(model);
  }
  ~MujocoPeer() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
};

/// ns per step of MuJoCo: hover thrust along the body's z each step (xfrc_applied, world frame,
/// at the vehicle's centre of mass), as raw Bullet stepping applies its four rotor forces.
double mujocoNsPerStep(const Scenario& sc, int steps) {
  MujocoPeer peer(sc);
  mjData* d = peer.data;
  const double thrust = (sc.setup.vehicles.front().params.mass_kg + sc.setup.payload.mass_kg) *
                        sc.setup.sim.gravity_m_s2;
  const auto start = Clock::now();
  for (int i = 0; i < steps; ++i) {
    const mjtNum* R = d->xmat + 9 * 1;  // body 1 (the vehicle), row-major world-from-body
    for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * 1 + k] = thrust * R[3 * k + 2];
    mj_step(peer.model, d);
  }
  const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
  benchmark::DoNotOptimize(d->qpos[0]);
  return ns / steps;
}

double bulletNsPerStep(const Scenario& sc, int steps, HingeStopModel stop_model) {
  VehicleModel model(sc.setup.vehicles[0].params, sc.setup.payload, sc.setup.sim.gravity_m_s2,
                     1.0 / sc.setup.sim.rates.physics_rate_hz, sc.setup.sim.ground, stop_model);
  model.setInitialState(sc.setup.vehicles[0].initial);
  const double f = (sc.setup.vehicles[0].params.mass_kg + sc.setup.payload.mass_kg) *
                   sc.setup.sim.gravity_m_s2 / 4;
  const auto start = Clock::now();
  for (int i = 0; i < steps; ++i) {
    model.applyRotorForces({f, f, f, f});
    model.step();
  }
  const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
  benchmark::DoNotOptimize(model.state());
  return ns / steps;
}

double fullLoopNsPerTick(const Scenario& sc) {
  const auto start = Clock::now();
  const RunOutput out = runScenario(sc);
  const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
  return ns / static_cast<double>(out.result.ticks);
}

/// Wall time of the CLI writing telemetry.csv, scenario.yaml and summary.json, per tick.
double cliNsPerTick(const std::filesystem::path& out_dir) {
  const std::string binary = std::string(SLUNGSIM_BINARY_DIR) + "/slungsim";
  const std::string world = std::string(SLUNGSIM_WORLDS_DIR) + "/abrupt-stop.yaml";
  const std::string duration = "duration_s=" + std::to_string(static_cast<int>(kSimulated_s));
  std::vector<std::string> args = {binary,   "run",   world,           "--set",
                                   duration, "--out", out_dir.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto start = Clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + binary);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(binary + " run abrupt-stop failed");
  }
  return ns / (kSimulated_s * 1000.0);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main() {
  const Scenario sc = abruptStop();
  const int steps = static_cast<int>(kSimulated_s * sc.setup.sim.rates.physics_rate_hz);
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("slungsim-peer-" + std::to_string(getpid()));
  std::map<std::string, std::function<double()>> cases = {
      {"mujoco_euler", [&] { return mujocoNsPerStep(sc, steps); }},
      {"bullet_raw", [&] { return bulletNsPerStep(sc, steps, HingeStopModel::Speculative); }},
      {"bullet_raw_world_path",
       [&] { return bulletNsPerStep(sc, steps, HingeStopModel::BulletJointLimit); }},
      {"full_loop", [&] { return fullLoopNsPerTick(sc); }},
      {"cli", [&] { return cliNsPerTick(out); }},
  };
  std::map<std::string, std::vector<double>> ns;
  for (int round = 0; round < kRounds; ++round) {
    for (auto& [name, run] : cases) ns[name].push_back(run());
  }
  std::filesystem::remove_all(out);
  std::printf("abrupt-stop world, %.0f s at %.0f Hz, medians of %d interleaved rounds (ns/tick):\n",
              kSimulated_s, sc.setup.sim.rates.physics_rate_hz, kRounds);
  for (auto& [name, v] : ns) {
    std::printf("  %-22s %7.1f   (rounds:", name.c_str(), median(v));
    for (double x : v) std::printf(" %.0f", x);
    std::printf(")\n");
  }
  const double mujoco = median(ns["mujoco_euler"]), raw = median(ns["bullet_raw"]);
  const double full = median(ns["full_loop"]), cli = median(ns["cli"]);
  std::printf("CLI / MuJoCo Euler           = %.2f  (target <= 0.90)\n", cli / mujoco);
  std::printf("raw Bullet / MuJoCo Euler    = %.2f\n", raw / mujoco);
  std::printf("full loop / raw (ticks/s)    = %.2f  (target >= 0.95)\n", raw / full);
  std::printf("raw: direct / world path     = %.2f\n", raw / median(ns["bullet_raw_world_path"]));
  return 0;
}
