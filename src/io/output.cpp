#include "tmbs/io/output.hpp"

#include <cerrno>
#include <cstring>
#include <string>

namespace tmbs::io {

Result<void> finish_output(std::FILE* out) {
  if (std::fflush(out) != 0 || std::ferror(out) != 0) {
    return Error{std::string("cannot write the output: ") + std::strerror(errno)};
  }
  return success();
}

}  // namespace tmbs::io
