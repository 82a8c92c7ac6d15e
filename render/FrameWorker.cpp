#include "render/FrameWorker.hpp"

namespace slungsim {

FrameWorker::FrameWorker(Consumer consumer, std::size_t queue_capacity)
    : consumer_(std::move(consumer)), capacity_(queue_capacity < 1 ? 1 : queue_capacity) {
  thread_ = std::thread([this] { run(); });
}

FrameWorker::~FrameWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void FrameWorker::run() {
  for (;;) {
    std::pair<Image, int> item;
    bool failed = false;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stop_ and drained
      item = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
      failed = static_cast<bool>(error_);
    }
    cv_.notify_all();
    std::exception_ptr err;
    try {
      if (!failed) consumer_(item.first, item.second);
    } catch (...) {
      err = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      if (err && !error_) error_ = err;
      if (!err) ++done_;
      busy_ = false;
      free_.push_back(std::move(item.first));
    }
    cv_.notify_all();
  }
}

void FrameWorker::rethrowIfFailed() {
  if (error_) {
    auto e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

Image FrameWorker::acquire() {
  std::lock_guard lock(mutex_);
  if (free_.empty()) return Image{};
  Image img = std::move(free_.back());
  free_.pop_back();
  return img;
}

void FrameWorker::submit(Image frame) {
  std::unique_lock lock(mutex_);
  rethrowIfFailed();
  cv_.wait(lock, [&] { return queue_.size() < capacity_ || error_ || stop_; });
  rethrowIfFailed();
  queue_.emplace_back(std::move(frame), submitted_++);
  lock.unlock();
  cv_.notify_all();
}

void FrameWorker::finish() {
  {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  rethrowIfFailed();
}

int FrameWorker::framesDone() const {
  std::lock_guard lock(mutex_);
  return done_;
}

}  // namespace slungsim
