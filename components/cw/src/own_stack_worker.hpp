// Work run on a thread of the worker's own, with a stack of a size it chooses. The planner's
// second-order automatic differentiation of the motorcycle model needs about 60 KiB of stack
// (Eigen's AutoDiff temporaries, 1.2 KB each), which a small process limit (ulimit -s 64, or a
// thread's default under it) does not leave: on the caller's stack it crashed there.
#pragma once

#include <pthread.h>

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>

namespace aras::cw::detail {

class OwnStackWorker {
 public:
  // Throws std::system_error when the thread cannot be made.
  explicit OwnStackWorker(std::size_t stack_bytes);
  ~OwnStackWorker();
  OwnStackWorker(const OwnStackWorker&) = delete;
  OwnStackWorker& operator=(const OwnStackWorker&) = delete;

  // Runs `work` on the worker's thread and returns when it has; what it throws is rethrown here.
  void run(const std::function<void()>& work);

 private:
  static void* main(void* self);
  void loop();

  pthread_t thread_{};
  std::mutex mutex_;
  std::condition_variable changed_;
  const std::function<void()>* work_ = nullptr;  // set by run(), cleared when done
  std::exception_ptr error_;
  bool stop_ = false;
};

}  // namespace aras::cw::detail
