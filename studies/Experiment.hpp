#pragma once
// An experiment: a base scenario, fixed overrides, and the runs to make of it — a cartesian grid,
// zipped groups that advance together, random draws, seed replicates (studies/README.md). It is
// plain data; ExperimentLoader reads it from YAML with positioned errors, expandRuns() turns it
// into the deterministic run list. Every value is kept as the `--set` text it stands for, so a
// run is exactly `slungsim run BASE --set ...` with its overrides.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace slungsim {

/// One swept key and the values it takes (as --set value text).
struct SweptKey {
  std::string key;
  std::vector<std::string> values;
};

/// A random draw for one key: uniform [a, b], log-uniform [a, b], normal (mean, sd), or a choice.
struct RandomKey {
  enum class Kind { Uniform, LogUniform, Normal, Choice };
  std::string key;
  Kind kind = Kind::Uniform;
  double a = 0.0, b = 0.0;           ///< bounds, or mean and sd for Normal
  std::vector<std::string> choices;  ///< for Choice
};

struct Experiment {
  std::string source_path;  ///< the experiment file (for messages)
  std::string name;         ///< file stem unless given
  std::string description;
  std::string base;                        ///< shipped world name or scenario path, as written
  std::string base_path;                   ///< resolved scenario file
  std::vector<std::string> fixed_set;      ///< "key=value" overrides of every run
  std::vector<SweptKey> grid;              ///< cartesian product, first key slowest
  std::vector<std::vector<SweptKey>> zip;  ///< groups whose lists advance together
  int random_count = 0;
  std::uint64_t random_seed = 0;
  std::vector<RandomKey> random;
  std::vector<std::uint64_t> seeds;  ///< empty: the base scenario's own seed
  bool keep_telemetry = false;       ///< outputs: [summary, telemetry]
  /// Where each swept or fixed key is written ("file:line:col"), for messages.
  std::map<std::string, std::string> key_locations;

  /// Every swept key in column order: grid, zip groups, random (not the seed).
  std::vector<std::string> sweptKeys() const;
};

/// One run of an experiment.
struct SweepRun {
  std::size_t index = 0;
  std::string id;  ///< 16 hex digits: a hash of the base and the resolved overrides
  std::vector<std::pair<std::string, std::string>> values;  ///< swept key -> value text
  bool has_seed = false;
  std::uint64_t seed = 0;
  std::vector<std::string> overrides;  ///< fixed_set, then the swept values, then seed=...
};

class ExperimentLoader {
 public:
  /// Throws ScenarioError ("file:line:col: key 'grid.x': ...") for any bad input.
  static Experiment loadFile(const std::string& path);
  static Experiment loadString(const std::string& yaml, const std::string& name_for_messages);
};

/// The run list of an experiment without holding it: run i is made from its index when asked
/// (grid points, zip groups and seeds by mixed-radix arithmetic; random draws from checkpoints of
/// their generator every kDrawBlock draws), so memory does not grow with the run count and a
/// shard makes only its own runs. The order is the one of expandRuns. `experiment` must outlive
/// the list.
class RunList {
 public:
  static constexpr std::size_t kDrawBlock = 1024;
  explicit RunList(const Experiment& experiment);
  const Experiment& experiment() const { return *e_; }
  std::size_t size() const { return size_; }
  /// Run `index` (< size()), equal to expandRuns(experiment)[index]. Thread-safe.
  SweepRun at(std::size_t index) const;
  /// The first run (in run order) identical to an earlier one, and the earliest such one: only
  /// random draws can repeat a combination (the loader rejects repeated grid, zip and seed
  /// values). Costs one pass over the draws, not over the runs.
  std::optional<std::pair<std::size_t, std::size_t>> firstRepeatedRun() const;

 private:
  /// The values of draw `j` (a number, or a choice's index), one per random key.
  std::vector<double> drawValues(std::size_t j) const;
  std::string drawText(std::size_t key, double value) const;

  const Experiment* e_;
  std::size_t size_ = 1, replicates_ = 1;
  std::vector<std::size_t> dim_sizes_;        ///< grid keys, zip groups, draws (last fastest)
  std::vector<std::mt19937_64> checkpoints_;  ///< generator state before draw k * kDrawBlock
  mutable std::mutex cache_mutex_;
  mutable std::size_t cached_block_ = SIZE_MAX;
  mutable std::vector<double> cached_draws_;  ///< that block's values, keys fastest
};

/// The run list, in its one deterministic order: grid points (last key fastest) x zip groups x
/// random draws x seeds (fastest). Random draws are made once from the experiment's own seed and
/// shared by every grid point (common random numbers). Holds every run: for small experiments
/// and tests; the sweep itself goes through RunList.
std::vector<SweepRun> expandRuns(const Experiment& experiment);

/// Hash of the whole run list (base, ids, outputs): shards and merges of one experiment share it.
std::string experimentHash(const Experiment& experiment, const std::vector<SweepRun>& runs);
/// The same hash, made run by run (memory independent of the run count).
std::string experimentHash(const RunList& runs);

/// 64-bit FNV-1a of `text`, finalised, as 16 lower-case hex digits (stable across platforms).
std::string stableHash(const std::string& text);

}  // namespace slungsim
