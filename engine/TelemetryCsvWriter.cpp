#include "engine/TelemetryCsvWriter.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "engine/OutputFiles.hpp"
#include "engine/Telemetry.hpp"

namespace slungsim {
namespace {
constexpr std::size_t kBufferBytes = 64 * 1024;
}

TelemetryCsvWriter::TelemetryCsvWriter(std::string path, std::vector<TelemetryColumn> columns)
    : path_(std::move(path)), temporary_(temporaryPathFor(path_)), columns_(std::move(columns)) {
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    failed_ = true;
    const std::string message = "cannot write " + temporary_ + ": " + std::strerror(errno);
    temporary_.clear();  // nothing was created
    throw std::runtime_error(message);
  }
  buffer_.reserve(kBufferBytes + 1024);
  appendCsvHeader(buffer_, columns_);
}

TelemetryCsvWriter::~TelemetryCsvWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

void TelemetryCsvWriter::fail(const std::string& what) {
  failed_ = true;
  const std::string message = what + ": " + std::strerror(errno);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temporary_.c_str());
  temporary_.clear();
  throw std::runtime_error(message);
}

void TelemetryCsvWriter::flushBuffer() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed for " + temporary_);
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void TelemetryCsvWriter::write(const SimSample& sample) {
  if (failed_ || fd_ < 0) throw std::logic_error("TelemetryCsvWriter: write after finish/failure");
  appendCsvRow(buffer_, sample, columns_);
  ++rows_;
  if (buffer_.size() >= kBufferBytes) flushBuffer();
}

void TelemetryCsvWriter::finish() {
  if (failed_ || fd_ < 0) throw std::logic_error("TelemetryCsvWriter: finish twice/after failure");
  flushBuffer();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("write failed for " + temporary_);
}

void TelemetryCsvWriter::commit() {
  finish();
  if (::rename(temporary_.c_str(), path_.c_str()) != 0)
    fail("cannot rename " + temporary_ + " to " + path_);
  temporary_.clear();
}

}  // namespace slungsim
