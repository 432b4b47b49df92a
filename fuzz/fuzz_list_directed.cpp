// libFuzzer target: the list-directed reader (READ(5,*)) over arbitrary bytes. The first byte
// picks the line cap (short caps reach the too-long path); each later read is chosen by the
// next byte of a small script taken from the input's head. Checks the reader's contract: a
// failed read leaves the variables unchanged, a successful one leaves them finite and in
// their domain, and the reads end.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <sstream>
#include <string>

#include "tmbs/menu/list_directed.hpp"

namespace {

using tmbs::menu::ListDirectedReader;
using tmbs::menu::ReadResult;
using tmbs::menu::RealDomain;
using tmbs::menu::RealField;

void check(bool condition) {
  if (!condition) {
    std::abort();
  }
}

constexpr std::array<RealField, 6> kFields{{{"L1", RealDomain::kPositive},
                                            {"L2", RealDomain::kAny},
                                            {"L3", RealDomain::kPositive},
                                            {"L4", RealDomain::kAny},
                                            {"L5", RealDomain::kPositive},
                                            {"L6", RealDomain::kAny}}};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kScriptBytes = 8;
  if (size < kScriptBytes) {
    return 0;
  }
  const std::size_t max_line_length = std::size_t{1} + data[0] % 64 * 16;
  const std::span<const std::uint8_t> script(data + 1, kScriptBytes - 1);
  std::istringstream in(
      std::string(reinterpret_cast<const char*>(data) + kScriptBytes, size - kScriptBytes));
  ListDirectedReader reader(in, max_line_length);
  std::array<double, 6> values{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  int integer = 7;
  // Every read takes at least one line, so the reads end after at most size + 1 of them.
  for (std::size_t n = 0; n <= size + 1; ++n) {
    const std::uint8_t op = script[n % script.size()];
    const int line_before = reader.line_number();
    ReadResult result;
    if (op % 3 == 0) {
      const std::size_t count = std::size_t{1} + op / 3 % 6;
      const std::array<double, 6> before = values;
      result = reader.read_reals(std::span<double>(values.data(), count),
                                 std::span<const RealField>(kFields.data(), count));
      if (result.ok()) {
        for (std::size_t k = 0; k < count; ++k) {
          check(std::isfinite(values[k]));
          check(kFields[k].domain != RealDomain::kPositive || values[k] > 0.0 ||
                values[k] == before[k]);
        }
      } else {
        check(values == before);
        check(!result.message.empty());
      }
    } else if (op % 3 == 1) {
      const int before = integer;
      result = reader.read_integer(integer, "N");
      if (!result.ok()) {
        check(integer == before);
      }
    } else {
      result = reader.read_pause();
    }
    check(reader.line_number() >= line_before);
    if (result.kind == ReadResult::Kind::kEndOfInput) {
      return 0;
    }
    check(reader.line_number() > line_before);  // every read that did not end took a line
  }
  std::abort();  // more reads than lines: the reader did not advance
}
