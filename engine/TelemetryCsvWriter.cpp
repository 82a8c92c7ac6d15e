#include "engine/TelemetryCsvWriter.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "engine/OutputFiles.hpp"
#include "engine/Telemetry.hpp"

namespace slungsim {
namespace {
constexpr std::size_t kRowsPerBlock = 256;  // 2.56 s of a 100 Hz log; 96 KiB of 47 columns

/// Writes all of `text`; returns 0 or the errno of the failed write.
int writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : EIO;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}
}  // namespace

TelemetryCsvWriter::TelemetryCsvWriter(std::string path, std::vector<TelemetryColumn> columns)
    : path_(std::move(path)), temporary_(temporaryPathFor(path_)), columns_(std::move(columns)) {
  filling_.reserve(kRowsPerBlock * columns_.size());
  // The worker blocks every signal (it inherits the mask it is created with): SIGINT/SIGTERM
  // reach the thread that runs the loop, as without the worker. It starts before the temporary
  // is created, so that a file on disk means the loop's thread has its own mask back (what
  // tests/studies/SweepCliTest.cpp relies on when it signals a run it saw start).
  sigset_t all, previous;
  sigfillset(&all);
  pthread_sigmask(SIG_SETMASK, &all, &previous);
  worker_ = std::thread([this] { formatLoop(); });
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    failed_ = true;
    const std::string message = "cannot write " + temporary_ + ": " + std::strerror(errno);
    temporary_.clear();  // nothing was created
    abandonWorker();
    throw std::runtime_error(message);
  }
  std::string header;
  appendCsvHeader(header, columns_);
  if (const int error = writeAll(fd_, header)) {
    abandonWorker();
    fail("write failed for " + temporary_, error);
  }
}

TelemetryCsvWriter::~TelemetryCsvWriter() {
  abandonWorker();
  if (fd_ >= 0) ::close(fd_);
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

void TelemetryCsvWriter::abandonWorker() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    handed_.clear();  // abandoned: nothing more is written
  }
  changed_.notify_all();
  worker_.join();
}

void TelemetryCsvWriter::fail(const std::string& what, int error_number) {
  failed_ = true;
  const std::string message = what + ": " + std::strerror(error_number);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temporary_.c_str());
  temporary_.clear();
  throw std::runtime_error(message);
}

void TelemetryCsvWriter::formatLoop() {
  std::vector<double> block;
  std::string text;
  const std::size_t n = columns_.size();
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !handed_.empty() || stopping_; });
      if (handed_.empty()) return;  // stopping with nothing left
      block.swap(handed_);
    }
    changed_.notify_all();  // the loop may fill the next block
    text.clear();
    for (std::size_t row = 0; row * n < block.size(); ++row) {
      for (std::size_t c = 0; c < n; ++c) {
        appendNumber(text, block[row * n + c]);
        text += c + 1 < n ? ',' : '\n';
      }
    }
    block.clear();
    const int error = write_errno_ == 0 ? writeAll(fd_, text) : 0;
    if (error != 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      write_errno_ = error;
    }
  }
}

void TelemetryCsvWriter::checkWorker() {
  int error = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    error = write_errno_;
  }
  if (error != 0) {
    stopWorker();
    fail("write failed for " + temporary_, error);
  }
}

void TelemetryCsvWriter::handOver() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return handed_.empty(); });
    handed_.swap(filling_);
  }
  changed_.notify_all();
  filling_.clear();
  filling_.reserve(kRowsPerBlock * columns_.size());
}

void TelemetryCsvWriter::stopWorker() {
  if (!worker_.joinable()) return;
  if (!filling_.empty()) handOver();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void TelemetryCsvWriter::write(const SimSample& sample) {
  if (failed_ || fd_ < 0) throw std::logic_error("TelemetryCsvWriter: write after finish/failure");
  for (const TelemetryColumn& column : columns_) filling_.push_back(column.value(sample));
  ++rows_;
  if (filling_.size() >= kRowsPerBlock * columns_.size()) {
    checkWorker();
    handOver();
  }
}

void TelemetryCsvWriter::finish() {
  if (failed_ || fd_ < 0) throw std::logic_error("TelemetryCsvWriter: finish twice/after failure");
  stopWorker();
  checkWorker();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("write failed for " + temporary_, errno);
}

void TelemetryCsvWriter::commit() {
  finish();
  if (::rename(temporary_.c_str(), path_.c_str()) != 0)
    fail("cannot rename " + temporary_ + " to " + path_, errno);
  temporary_.clear();
}

}  // namespace slungsim
