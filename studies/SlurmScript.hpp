#pragma once
// Slurm job-array scripts for a sweep: one array task per shard
// (`--shard ${SLURM_ARRAY_TASK_ID}/N`, N fixed when written), and a merge job that depends on the
// whole array having succeeded.

#include <string>

namespace slungsim {

struct SlurmOptions {
  std::string slungsim_path;    ///< absolute path of the slungsim binary
  std::string experiment_path;  ///< absolute
  std::string out_dir;          ///< absolute; the cluster's shared file system
  std::string name = "sweep";   ///< the experiment's name (job names)
  int tasks = 1;                ///< array tasks = shards
  int cpus_per_task = 1;        ///< also the sweep's --jobs inside each task
  std::string partition;        ///< empty: the cluster's default
  std::string time_limit;       ///< HH:MM:SS, empty: the partition's default
  std::string output = "runs";  ///< the sweep's --output (runs: a folder per run; rows)
};

/// Throws std::invalid_argument for a bad option (tasks < 1, a malformed time, ...).
void checkSlurmOptions(const SlurmOptions& options);
std::string slurmArrayScript(const SlurmOptions& options);
std::string slurmMergeScript(const SlurmOptions& options);
/// The shell command that submits both, the merge after the array (afterok).
std::string slurmSubmitCommand(const SlurmOptions& options);

/// `text` as one single-quoted shell word.
std::string shellQuote(const std::string& text);

}  // namespace slungsim
