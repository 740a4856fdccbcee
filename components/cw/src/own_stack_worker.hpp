// Work run on a thread of the worker's own, with a stack of a size it chooses. The planner
// (Ipopt and MUMPS, the second-order automatic differentiation of the motorcycle model, whose
// temporaries each carry a gradient and a Hessian) needs more stack than a small process limit
// (ulimit -s 64, or a thread's default under it) leaves: on the caller's stack it crashed there.
#pragma once

#include <pthread.h>

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <type_traits>

namespace aras::cw::detail {

class OwnStackWorker {
 public:
  // Throws std::system_error when the thread cannot be made.
  explicit OwnStackWorker(std::size_t stack_bytes);
  ~OwnStackWorker();
  OwnStackWorker(const OwnStackWorker&) = delete;
  OwnStackWorker& operator=(const OwnStackWorker&) = delete;

  // Runs `work` on the worker's thread and returns when it has; what it throws is rethrown here.
  // `work` is called through a pointer, not copied into a std::function: a plan's cycle must
  // not allocate.
  template <class Work>
  void run(Work&& work) {
    run(&work, [](void* context) { (*static_cast<std::remove_reference_t<Work>*>(context))(); });
  }

 private:
  void run(void* context, void (*call)(void*));
  static void* main(void* self);
  void loop();

  pthread_t thread_{};
  std::mutex mutex_;
  std::condition_variable changed_;
  void* context_ = nullptr;  // set by run(), cleared when done
  void (*call_)(void*) = nullptr;
  std::exception_ptr error_;
  bool stop_ = false;
};

}  // namespace aras::cw::detail
