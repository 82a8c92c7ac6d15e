#include "engine/OutputFiles.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace slungsim {
namespace {

namespace fs = std::filesystem;

/// The pid in a name ending in ".tmp<digits>", or 0 when the name has no such suffix.
long temporaryOwnerPid(const std::string& name) {
  const auto pos = name.rfind(".tmp");
  if (pos == std::string::npos || pos + 4 >= name.size()) return 0;
  long pid = 0;
  for (size_t i = pos + 4; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || pid > 1'000'000'000) return 0;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid;
}

bool processExists(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::string osError(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

/// An exclusive flock on a folder for as long as it lives.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir) {
    fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error(osError("cannot open output folder", dir));
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno != EINTR) {
        const std::string message = osError("cannot lock output folder", dir);
        ::close(fd_);
        throw std::runtime_error(message);
      }
    }
  }
  ~FolderLock() { ::close(fd_); }  // closing releases the lock
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

std::string temporaryPathFor(const std::string& final_path) {
  return final_path + ".tmp" + std::to_string(::getpid());
}

void removeStaleTemporaries(const std::string& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = temporaryOwnerPid(it->path().filename().string());
    if (pid > 0 && pid != ::getpid() && !processExists(pid)) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

void commitTogether(const std::string& dir,
                    const std::vector<std::pair<std::string, std::string>>& temporary_to_final) {
  auto removeAll = [&] {
    std::error_code ignored;
    for (const auto& [tmp, unused] : temporary_to_final) fs::remove(tmp, ignored);
  };
  try {
    const FolderLock lock(dir);
    for (const auto& [tmp, target] : temporary_to_final) {
      if (::rename(tmp.c_str(), target.c_str()) != 0) {
        throw std::runtime_error(osError("cannot rename " + tmp + " to", target));
      }
    }
  } catch (...) {
    removeAll();
    throw;
  }
}

void writeTemporaryFile(const std::string& temporary, const std::string& contents) {
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(osError("cannot write", temporary));
  size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string message = osError("write failed for", temporary);
      ::close(fd);
      ::unlink(temporary.c_str());
      throw std::runtime_error(message);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) {
    const std::string message = osError("write failed for", temporary);
    ::unlink(temporary.c_str());
    throw std::runtime_error(message);
  }
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string tmp = temporaryPathFor(path);
  writeTemporaryFile(tmp, contents);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string message = osError("cannot rename " + tmp + " to", path);
    ::unlink(tmp.c_str());
    throw std::runtime_error(message);
  }
}

}  // namespace slungsim
