#pragma once
// The fixed-step loop of a team (issue 19): several vehicles carrying one rigid-body payload
// (engine/TeamModel.hpp), flown by one TeamController (controllers/TeamController.hpp) on the
// payload's reference. Tick k, at t_k = k dt, as the single vehicle's loop (engine/Simulation.hpp):
//   1. every control_period_ticks: every vehicle's Observation (its own line's direction as its
//      alpha/beta) and the payload's state -> TeamController::update -> one Command per vehicle,
//      mixed into rotor forces and held (zero-order hold);
//   2. observers whose period divides k get the TeamSample of t_k;
//   3. motor lag, rotor forces (as the vehicles' rotor faults deliver them,
//   engine/RotorFaults.hpp),
//      exactly one physics step of dt.
// After the last tick observers get the final state. A state that is not finite or leaves the
// divergence limits stops the run with Diverged; two vehicles, two lines or a vehicle and
// another's line touching stop it with Crashed, named (engine/TeamGeometry.hpp), and so does a
// vehicle turned upside down (tilt beyond 90 degrees: the team turned over); a throwing law
// gives ControllerError; the stop flag Interrupted.
//
// A loop of its own beside Simulation, sharing its parts (Mixer, the motor lag's exact
// discretisation, RunResult): the single vehicle's loop is tuned tick by tick and its telemetry's
// bytes are pinned, and a team's sample has another shape (a payload pose, N lines). Not yet
// here: sensors, input noise, timing jitter, wind and drag on the team's bodies, the ground.

#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "controllers/TeamController.hpp"
#include "engine/Mixer.hpp"
#include "engine/Params.hpp"
#include "engine/RunResult.hpp"
#include "engine/TeamGeometry.hpp"
#include "engine/TeamModel.hpp"

namespace slungsim {

/// Everything a TeamSimulation is built from (parameters only). Line i hangs from vehicle i.
struct TeamSetup {
  TeamBodyParams bodies;
  TeamInitialState initial;
  SimulationParams sim;          ///< rates, duration, gravity, divergence limits (no ground yet)
  double line_radius_m = 0.003;  ///< for contacts between lines (engine/TeamGeometry.hpp)
};

/// The team at one tick: what telemetry logs and metrics read.
struct TeamSample {
  double t_s = 0.0;
  std::int64_t tick = 0;
  TeamKinematics bodies;
  std::vector<double> line_tension_N;
  std::vector<bool> line_taut;
  std::vector<Command> commands;            ///< held, per vehicle
  std::vector<RotorValues> rotor_thrust_N;  ///< after the lag, per vehicle
  Reference payload_reference;
};

/// What a team run measured over its ticks (NaN: never happened).
struct TeamMetrics {
  double payload_position_error_rms_m = 0.0;  ///< |p - p_ref| over every tick
  double payload_position_error_max_m = 0.0;
  double payload_tilt_max_rad = 0.0;  ///< angle of the payload's z axis from vertical
  double payload_tilt_rms_rad = 0.0;
  /// The payload's swing relative to the formation: the angle from down-vertical of the line from
  /// the vehicles' centroid to the payload's CoM, less its value at the start.
  double payload_swing_max_rad = 0.0;
  double min_vehicle_gap_m = std::numeric_limits<double>::infinity();
  struct Line {
    double max_tension_N = 0.0;
    std::int64_t snatches = 0;  ///< slack -> taut transitions
    double first_taut_s = std::numeric_limits<double>::quiet_NaN();
  };
  std::vector<Line> lines;
  struct Vehicle {
    double tilt_max_rad = 0.0;
    double thrust_max_N = 0.0;
  };
  std::vector<Vehicle> vehicles;
};

/// Everything of a TeamSimulation that moves, copied: the bodies' coordinates, each vehicle's held
/// command and motor state, the team law (a clone, with its integrals and filters), the tick, the
/// result and the metrics so far. setState() of a state taken from a TeamSimulation of the same
/// setup continues bit for bit as the one it was taken from.
struct TeamState {
  MultibodyState bodies;
  struct Vehicle {
    Command held;
    RotorValues rotor_command_N{}, rotor_force_N{};
    bool first_command = true;
  };
  std::vector<Vehicle> vehicles;
  std::shared_ptr<const TeamController> controller;  ///< null when the law cannot be cloned
  std::int64_t tick = 0;
  RunResult result;
  bool finished = false;
  TeamMetrics metrics;
  std::vector<bool> line_taut;
  double error_sq_sum = 0.0, tilt_sq_sum = 0.0;
  std::int64_t tracked = 0;
};

/// The plant a team law may know, from the setup: each vehicle's PlantModel (as plantModelFor)
/// with its static share of the payload's weight (the least-norm tensions of plumb lines holding
/// the level payload) as its payload_mass_kg and its line's length as rod_length_m. The laws
/// take the attachment on the vehicle at hinge_offset_m = -point_B_m.z() below the CoM.
TeamPlantModel teamPlantModel(const TeamSetup& setup);

class TeamSimulation {
 public:
  using Observer = std::function<void(const TeamSample&)>;
  /// Throws std::invalid_argument for inconsistent rates, a line that does not hang from its own
  /// vehicle's index, or non-physical parameters.
  TeamSimulation(const TeamSetup& setup, std::unique_ptr<TeamController> controller,
                 std::shared_ptr<const ReferenceTrajectory> payload_reference);

  void addObserver(int period_ticks, Observer callback);
  RunResult run(const std::atomic<bool>* stop_requested = nullptr);
  bool step();
  void interrupt();
  bool finished() const { return finished_; }
  RunResult result() const;
  const TeamMetrics& metrics() const { return metrics_; }
  TeamSample sample() const;
  /// Everything that moves (TeamState). Throws std::logic_error when the team law cannot be
  /// cloned (its state could not be restored).
  TeamState state() const;
  /// Restores a state of a TeamSimulation of the same setup. Throws std::invalid_argument for a
  /// state of another team (vehicle or coordinate counts) or without a law.
  void setState(const TeamState& state);
  const TeamModel& bodies() const { return *model_; }
  const TeamSetup& setup() const { return setup_; }
  const TeamPlantModel& plant() const { return plant_; }
  std::int64_t tick() const { return tick_; }
  double time_s() const { return static_cast<double>(tick_) * dt_s_; }

 private:
  struct VehicleRuntime {
    explicit VehicleRuntime(const RotorParams& rotors) : mixer(rotors) {}
    Mixer mixer;
    double motor_blend = 1.0;
    Command held;
    RotorValues rotor_command_N{}, rotor_force_N{};
    bool first_command = true;
  };
  bool updateController(double t);
  void fillObservations();
  bool endedByTheStep();
  void track();
  void finish(RunStatus status, std::string message);
  void notifyObservers(bool final_sample);

  TeamSetup setup_;
  TeamPlantModel plant_;
  double dt_s_;
  std::int64_t total_ticks_ = 0;
  std::unique_ptr<TeamModel> model_;
  std::unique_ptr<TeamController> controller_;
  std::shared_ptr<const ReferenceTrajectory> reference_;
  std::vector<VehicleRuntime> vehicles_;
  std::vector<Observation> observations_;  ///< scratch of a control tick
  std::vector<Command> commands_;
  TeamPayloadState payload_;
  std::vector<std::pair<int, Observer>> observers_;
  std::int64_t tick_ = 0;
  RunResult result_;
  bool finished_ = false;
  TeamMetrics metrics_;
  std::vector<bool> taut_;
  double swing_start_rad_ = 0.0;
  double error_sq_sum_ = 0.0, tilt_sq_sum_ = 0.0;
  std::int64_t tracked_ = 0;
};

}  // namespace slungsim
