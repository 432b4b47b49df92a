#pragma once
// Threads kept for the chains of PoseRowSolver::solve_rows from block to block: a thread
// started for each block may wait for the core of the thread that started it (the scheduler
// places it there), while a thread that has run before wakes on its own core when that is idle.

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tmbs::app {

class RowWorkers {
 public:
  /// Starts up to `count` threads (fewer where the system refuses more: size()).
  explicit RowWorkers(std::size_t count);
  /// Stops the threads (after the work started) and joins them.
  ~RowWorkers();
  RowWorkers(const RowWorkers&) = delete;
  RowWorkers& operator=(const RowWorkers&) = delete;

  std::size_t size() const { return threads_.size(); }

  /// Runs task(i) on thread i for i < count (at most size()) until wait(); `task` must not
  /// throw and must outlive the wait.
  void start(std::size_t count, const std::function<void(std::size_t)>& task);
  /// Returns when every task of the last start() has returned.
  void wait();

 private:
  void work(std::size_t index);

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t active_ = 0;        // threads 0..active_-1 have the task of this generation
  std::size_t pending_ = 0;       // of them, those still running it
  unsigned long generation_ = 0;  // counts start()
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace tmbs::app
