#pragma once
// An experiment: a base scenario, fixed overrides, and the runs to make of it — a cartesian grid,
// zipped groups that advance together, random draws, seed replicates (studies/README.md). It is
// plain data; ExperimentLoader reads it from YAML with positioned errors, expandRuns() turns it
// into the deterministic run list. Every value is kept as the `--set` text it stands for, so a
// run is exactly `slungsim run BASE --set ...` with its overrides.

#include <cstdint>
#include <map>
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

/// The run list, in its one deterministic order: grid points (last key fastest) x zip groups x
/// random draws x seeds (fastest). Random draws are made once from the experiment's own seed and
/// shared by every grid point (common random numbers).
std::vector<SweepRun> expandRuns(const Experiment& experiment);

/// Hash of the whole run list (base, ids, outputs): shards and merges of one experiment share it.
std::string experimentHash(const Experiment& experiment, const std::vector<SweepRun>& runs);

/// 64-bit FNV-1a of `text`, finalised, as 16 lower-case hex digits (stable across platforms).
std::string stableHash(const std::string& text);

}  // namespace slungsim
