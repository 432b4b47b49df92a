// The threads of PoseRowSolver::solve_rows's chains (row_workers.hpp).

#include "row_workers.hpp"

#include <system_error>

namespace tmbs::app {

RowWorkers::RowWorkers(std::size_t count) {
  threads_.reserve(count);
  try {
    for (std::size_t i = 0; i < count; ++i) {
      threads_.emplace_back([this, i] { work(i); });
    }
  } catch (const std::system_error&) {
    // Fewer threads: size() says how many.
  }
}

RowWorkers::~RowWorkers() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& thread : threads_) {
    thread.join();
  }
}

void RowWorkers::start(std::size_t count, const std::function<void(std::size_t)>& task) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    active_ = std::min(count, threads_.size());
    pending_ = active_;
    ++generation_;
  }
  wake_.notify_all();
}

void RowWorkers::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
}

void RowWorkers::work(std::size_t index) {
  unsigned long seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) {
      return;
    }
    seen = generation_;
    if (index >= active_) {
      continue;
    }
    const std::function<void(std::size_t)>& task = *task_;
    lock.unlock();
    task(index);
    lock.lock();
    if (--pending_ == 0) {
      done_.notify_all();
    }
  }
}

}  // namespace tmbs::app
