// The rows of `tmbs pose` and tmbs.forward solved in chains on several threads
// (PoseRowSolver::solve_rows): a row too far from the row before for a warm start is solved
// cold whatever came before it, so the rows from it on do not wait for the rows before.

#include <algorithm>
#include <array>
#include <chrono>
#include <exception>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "tmbs/app/pose_rows.hpp"

#include "row_workers.hpp"

namespace tmbs::app {
namespace {

/// The fewest rows a chain has: shorter ones are not worth a thread.
constexpr std::size_t kMinChainRows = 16;

}  // namespace

int row_threads(int requested) {
  if (requested > 0) {
    return std::min(requested, PoseRowSolver::kMaxRowThreads);
  }
  const unsigned cores = std::thread::hardware_concurrency();
  return std::clamp(static_cast<int>(std::min(cores, 1024U)), 1, PoseRowSolver::kMaxRowThreads);
}

bool PoseRowSolver::join_chain(const PoseRowSolver& chain, std::span<const Vector6d> lengths,
                               std::span<PoseRowAnswer> answers, std::size_t begin) {
  PoseRowAnswer& first = answers[begin];
  if (warm_) {
    // Solved cold as a row too far from the row before: so it is here only if it has a pose
    // (else the warm solve would follow) and is too far from this solver's previous row.
    if (!first.row.solved) {
      return false;
    }
    if (previous_w_) {
      if (!starts_cold_after(setup_, lengths[begin], previous_length_)) {
        return false;
      }
      // solve_pose_row's branch of a row not proven continuous with the previous one.
      const int sign = first.row.determinant_sign;
      const int previous_sign =
          reuse_.previous_sign ? *reuse_.previous_sign : determinant_sign(geometry_, *previous_w_);
      first.row.branch = sign != 0 && sign != previous_sign ? Branch::kChanged : Branch::kUnproven;
    } else {
      // No row before it has a pose: a first row, cold, no branch.
      first.row.branch = Branch::kNone;
      first.row.determinant_sign = 0;
    }
  }
  previous_w_ = chain.previous_w_;
  previous_length_ = chain.previous_length_;
  shared_ = chain.shared_;
  reuse_ = chain.reuse_;
  return true;
}

// (Out of line: inlined into solve_rows, 200,000 scattered rows took 2-3% more CPU time.)
[[gnu::noinline]] void PoseRowSolver::solve_range(std::span<const Vector6d> lengths,
                                                  std::span<PoseRowAnswer> answers,
                                                  std::size_t begin, std::size_t end,
                                                  bool after_rows_elsewhere) {
  for (std::size_t r = begin; r < end; ++r) {
    answers[r] =
        solve_row(lengths[r], r == begin && after_rows_elsewhere ? &lengths[r - 1] : nullptr);
  }
}

void PoseRowSolver::solve_rows(std::span<const Vector6d> lengths, std::span<PoseRowAnswer> answers,
                               int threads, const std::function<void()>& alongside,
                               const std::function<void()>& either) {
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  const std::size_t rows = std::min(lengths.size(), answers.size());
  const auto solve_range = [&](PoseRowSolver& solver, std::size_t begin, std::size_t end) {
    solver.solve_range(lengths, answers, begin, end, &solver != this && begin > 0);
  };
  // The cuts: the first row at or after each thread's share that starts cold after the row
  // before (any row with --cold). The thread that also runs `alongside` (the second) takes a
  // smaller share: on scattered rows `tmbs pose` writes a block in about a third of the time
  // it takes to solve it, and reads the next (`either`, here) in a tenth. (Shares balanced by
  // the measured times instead were slower: the thread that waits for the other sleeps, and
  // wakes late.)
  const std::size_t thread_count = static_cast<std::size_t>(std::clamp(threads, 1, kMaxRowThreads));
  const auto share_begin = [&](std::size_t t) {
    const double before = static_cast<double>(t) + (alongside && t == 1 ? 0.25 : 0.0);
    return static_cast<std::size_t>(static_cast<double>(rows) * before /
                                    static_cast<double>(thread_count));
  };
  std::array<std::size_t, kMaxRowThreads + 1> cuts{};
  std::size_t chain_count = 1;
  for (std::size_t t = 1; t < thread_count && rows >= 2 * kMinChainRows; ++t) {
    std::size_t cut = std::max(cuts[chain_count - 1] + kMinChainRows, share_begin(t));
    while (warm_ && cut < rows && !starts_cold_after(setup_, lengths[cut], lengths[cut - 1])) {
      ++cut;
    }
    if (cut + kMinChainRows > rows) {
      break;
    }
    cuts[chain_count++] = cut;
  }
  cuts[chain_count] = rows;
  // Chains 1.. on the kept threads (RowWorkers), each from no previous row, `alongside` after
  // chain 1 (alone where there is no chain 1); chain 0 here. At most `threads` threads run.
  const std::size_t tasks =
      chain_count > 1 ? chain_count - 1 : (alongside && thread_count > 1 ? 1 : 0);
  if (tasks > 0 && !workers_) {
    workers_ = std::make_shared<RowWorkers>(thread_count - 1);
  }
  const std::size_t started = tasks > 0 ? std::min(tasks, workers_->size()) : 0;
  // `either` goes after `alongside` where the rows cannot be shared (one chain: a trajectory)
  // and, by the last call's times, the other thread would still finish first; else after
  // chain 0, here.
  const bool either_alongside =
      either && started > 0 && chain_count == 1 && row_seconds_ > 0.0 &&
      alongside_seconds_ + either_seconds_ <= row_seconds_ * static_cast<double>(rows);
  std::vector<PoseRowSolver> chains(chain_count - 1, *this);
  // The chains', then alongside's and either's.
  std::vector<std::exception_ptr> errors(chain_count + 2);
  double alongside_seconds = 0.0;
  double either_seconds = 0.0;
  // A function (when given) run, its exception kept; its time [s].
  const auto run_timed = [&](const std::function<void()>& work, std::exception_ptr& error) {
    const Clock::time_point start = Clock::now();
    try {
      if (work) {
        work();
      }
    } catch (...) {
      error = std::current_exception();
    }
    return seconds_since(start);
  };
  const auto run_either = [&] { either_seconds = run_timed(either, errors[chain_count + 1]); };
  const auto run_alongside = [&] {
    alongside_seconds = run_timed(alongside, errors[chain_count]);
    if (either_alongside) {
      run_either();
    }
  };
  for (PoseRowSolver& chain : chains) {
    chain.previous_w_.reset();
    chain.shared_.clear();
    chain.reuse_.previous_sign.reset();
  }
  const std::function<void(std::size_t)> task = [&](std::size_t worker) {
    const std::size_t c = worker + 1;
    if (c < chain_count) {
      try {
        solve_range(chains[c - 1], cuts[c], cuts[c + 1]);
      } catch (...) {
        errors[c] = std::current_exception();
      }
    }
    if (worker == 0) {
      run_alongside();
    }
  };
  if (started > 0) {
    workers_->start(started, task);
  }
  const Clock::time_point start = Clock::now();
  try {
    solve_range(*this, 0, cuts[1]);
  } catch (...) {
    errors[0] = std::current_exception();
  }
  const double own_seconds = seconds_since(start);
  if (!either_alongside) {
    run_either();
  }
  if (started > 0) {
    workers_->wait();
  } else {
    run_alongside();  // no thread: after the rows
  }
  for (const std::exception_ptr& error : errors) {
    if (error) {
      std::rethrow_exception(error);
    }
  }
  // The times for where the next call's `either` runs: a row's solve (chain 0's rows, here),
  // each half the last call's, half this one's.
  if (cuts[1] > 0 && own_seconds > 0.0) {
    const bool timed = row_seconds_ > 0.0;
    const auto smooth = [timed](double& kept, double now) {
      kept = timed ? 0.5 * (kept + now) : now;
    };
    smooth(alongside_seconds_, alongside_seconds);
    smooth(either_seconds_, either_seconds);
    smooth(row_seconds_, own_seconds / static_cast<double>(cuts[1]));
  }
  for (std::size_t c = 1; c < chain_count; ++c) {
    if (c > started || !join_chain(chains[c - 1], lengths, answers, cuts[c])) {
      solve_range(*this, cuts[c], cuts[c + 1]);
    }
  }
}

}  // namespace tmbs::app
