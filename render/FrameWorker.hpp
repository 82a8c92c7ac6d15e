#pragma once
// One worker thread consuming frames from a bounded queue, so frame k is written/encoded while
// frame k+1 renders. Buffers are recycled (acquire() returns a free one). An exception thrown by
// the consumer is rethrown on the producer's next submit() or finish().

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "render/Image.hpp"

namespace slungsim {

class FrameWorker {
 public:
  using Consumer = std::function<void(const Image& frame, int frame_index)>;
  FrameWorker(Consumer consumer, std::size_t queue_capacity = 2);
  ~FrameWorker();  ///< stops without waiting for queued frames (use finish() to drain)
  FrameWorker(const FrameWorker&) = delete;
  FrameWorker& operator=(const FrameWorker&) = delete;

  /// A buffer to render into (recycled, may hold an older frame's pixels).
  Image acquire();
  /// Queues a frame; blocks while the queue is full.
  void submit(Image frame);
  /// Waits for every queued frame, joins the thread, rethrows a consumer error.
  void finish();
  int framesDone() const;

 private:
  void run();
  void rethrowIfFailed();

  Consumer consumer_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<Image, int>> queue_;
  std::vector<Image> free_;
  std::exception_ptr error_;
  bool stop_ = false, busy_ = false;
  int submitted_ = 0, done_ = 0;
  std::thread thread_;
};

}  // namespace slungsim
