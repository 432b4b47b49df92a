#include "tmbs/io/output.hpp"

#include <cerrno>
#include <cstring>
#include <mutex>
#include <string>

namespace tmbs::io {
namespace {

/// The first failed write to each stream that has failed (a process writes to stdout, and
/// perhaps to a file or two, so a short list is enough).
struct NotedFailures {
  std::mutex mutex;
  struct Failure {
    std::FILE* file = nullptr;
    int error_number = 0;
  };
  Failure failures[8];

  /// errno of the first failure noted for `file`, 0 when none was, -1 for one without errno.
  int find(std::FILE* file) {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const Failure& failure : failures) {
      if (failure.file == file) {
        return failure.error_number;
      }
    }
    return 0;
  }
  void note(std::FILE* file, int error_number) {
    const std::lock_guard<std::mutex> lock(mutex);
    Failure* free = nullptr;  // (a forgotten stream leaves a gap: look past it)
    for (Failure& failure : failures) {
      if (failure.file == file) {
        return;  // the first failure is the reason
      }
      if (failure.file == nullptr && free == nullptr) {
        free = &failure;
      }
    }
    if (free != nullptr) {
      *free = {file, error_number != 0 ? error_number : -1};
    }
  }
  void forget(std::FILE* file) {
    const std::lock_guard<std::mutex> lock(mutex);
    for (Failure& failure : failures) {
      if (failure.file == file) {
        failure = {};
      }
    }
  }
};

NotedFailures& noted_failures() {
  static NotedFailures failures;
  return failures;
}

}  // namespace

void note_write_failure(std::FILE* out, int error_number) {
  noted_failures().note(out, error_number);
}

void forget_write_failure(std::FILE* out) { noted_failures().forget(out); }

Result<void> finish_output(std::FILE* out) {
  if (const int noted = noted_failures().find(out); noted != 0) {
    return Error{std::string("cannot write the output: ") +
                 (noted > 0 ? std::strerror(noted) : "write error")};
  }
  errno = 0;
  if (std::fflush(out) != 0 || std::ferror(out) != 0) {
    return Error{std::string("cannot write the output: ") +
                 (errno != 0 ? std::strerror(errno) : "write error")};
  }
  return success();
}

}  // namespace tmbs::io
