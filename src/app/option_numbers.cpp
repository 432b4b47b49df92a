// The numbers of an option held to the command line's rule for the numbers of its text.

#include "tmbs/app/option_numbers.hpp"

#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "tmbs/io/numbers.hpp"

namespace tmbs::app {

Result<void> check_option_numbers(std::span<const double> values, std::string_view option) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    const std::string text = fmt::format("{}", values[k]);
    double read = 0.0;
    if (const io::NumberParse parsed = io::parse_real(text, read); parsed != io::NumberParse::kOk) {
      return Error{
          fmt::format("{}: value {} {}", option, k + 1, io::describe_number_failure(parsed, text))};
    }
  }
  return success();
}

}  // namespace tmbs::app
