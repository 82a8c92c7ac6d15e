#pragma once
// How every output file is written: to a temporary named `<final>.tmp<pid>` in the same folder,
// then renamed, so a file under its final name is always complete and two processes writing the
// same name never share a temporary. A set of files that belongs together (a run's telemetry and
// summary) is renamed under an exclusive lock on the folder, so concurrent runs into one folder
// leave one run's complete set, never a mix. Temporaries of processes that died (SIGKILL, power)
// are removed by the next writer into that folder.

#include <string>
#include <vector>

namespace slungsim {

/// `<final_path>.tmp<pid of this process>`.
std::string temporaryPathFor(const std::string& final_path);

/// Removes `*.tmp<pid>` files in `dir` whose process no longer exists. Never touches a live
/// process's temporaries or any other file. A missing folder is not an error.
void removeStaleTemporaries(const std::string& dir);

/// Renames every (temporary, final) pair in order while holding an exclusive flock on `dir`.
/// Throws std::runtime_error naming the file on failure (the temporaries are removed).
void commitTogether(const std::string& dir,
                    const std::vector<std::pair<std::string, std::string>>& temporary_to_final);

/// Atomic whole-file write used by every small output (JSON, Markdown): temporary, then rename.
/// Throws std::runtime_error naming the file (and the OS reason) on failure; no temporary is left.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Writes `contents` to `temporary` (created or truncated) and checks every write and the close.
/// Throws std::runtime_error naming the file and the OS reason; removes `temporary` on failure.
void writeTemporaryFile(const std::string& temporary, const std::string& contents);

}  // namespace slungsim
