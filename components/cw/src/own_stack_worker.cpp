#include "own_stack_worker.hpp"

#include <cerrno>
#include <system_error>

namespace aras::cw::detail {

OwnStackWorker::OwnStackWorker(std::size_t stack_bytes) {
  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  int error = pthread_attr_setstacksize(&attributes, stack_bytes);
  if (error == 0) error = pthread_create(&thread_, &attributes, &OwnStackWorker::main, this);
  pthread_attr_destroy(&attributes);
  if (error != 0) throw std::system_error(error, std::generic_category(), "planner thread");
}

OwnStackWorker::~OwnStackWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  pthread_join(thread_, nullptr);
}

void OwnStackWorker::run(void* context, void (*call)(void*)) {
  std::unique_lock<std::mutex> lock(mutex_);
  context_ = context;
  call_ = call;
  error_ = nullptr;
  changed_.notify_all();
  changed_.wait(lock, [this] { return context_ == nullptr; });
  if (error_) std::rethrow_exception(error_);
}

void* OwnStackWorker::main(void* self) {
  static_cast<OwnStackWorker*>(self)->loop();
  return nullptr;
}

void OwnStackWorker::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stop_ || context_ != nullptr; });
    if (context_ == nullptr) return;  // stopping with nothing to do
    void* context = context_;
    void (*call)(void*) = call_;
    lock.unlock();
    std::exception_ptr error;
    try {
      call(context);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    error_ = error;
    context_ = nullptr;
    changed_.notify_all();
  }
}

}  // namespace aras::cw::detail
