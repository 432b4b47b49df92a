#include "tmbs/menu/menu.hpp"

#include <cerrno>
#include <cstring>
#include <exception>
#include <istream>
#include <ostream>
#include <streambuf>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include "menu_session.hpp"

namespace tmbs::menu {
namespace {

using detail::kExitBadInput;
using detail::Menu;
using detail::MenuStop;
using detail::OutputFailed;

/// Passes text on to another stream, showing each run of blank lines as one (--compact): the
/// listing clears the screen with runs of up to 35 empty records.
class BlankLineCollapser : public std::streambuf {
 public:
  explicit BlankLineCollapser(std::ostream& target) : target_(target) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) {
      return traits_type::not_eof(c);
    }
    const char ch = traits_type::to_char_type(c);
    if (ch == '\n') {
      if (++newlines_in_a_row_ > 2) {
        return c;  // a second blank line in a row
      }
    } else {
      newlines_in_a_row_ = 0;
    }
    target_.put(ch);
    return target_ ? c : traits_type::eof();
  }
  int sync() override {
    target_.flush();
    return target_ ? 0 : -1;
  }

 private:
  std::ostream& target_;
  int newlines_in_a_row_ = 1;  // the start counts as the start of a line
};

/// Reports a failed write to standard output; a failed report to stderr is ignored.
int output_failed(std::ostream& err, int error_number) {
  fmt::print(err, "tmbs menu: cannot write the output: {}\n",
             error_number != 0 ? std::strerror(error_number) : "write error");
  err.flush();
  return kExitBadInput;
}

}  // namespace

int run_menu(std::istream& in, std::ostream& out, std::ostream& err, const MenuOptions& options) {
  MenuOptions checked = options;
  if (checked.tolerance_iteration_cap < 1) {
    checked.tolerance_iteration_cap = kToleranceIterationCap;
  }
  BlankLineCollapser collapser(out);
  std::ostream compact_out(&collapser);
  std::ostream& screen = checked.compact ? compact_out : out;
  try {
    Menu menu(in, screen, err, checked);
    return menu.run();
  } catch (const MenuStop& stop) {
    errno = 0;
    screen.flush();
    if (!screen) {
      return output_failed(err, errno);
    }
    return stop.status;
  } catch (const OutputFailed& failure) {
    return output_failed(err, failure.error_number);
  } catch (const std::exception& error) {
    screen.flush();
    fmt::print(err, "tmbs: internal error in the menu: {}\n", error.what());
    return kExitBadInput;
  }
}

}  // namespace tmbs::menu
