#pragma once
// Support of the menu session tests: a whole session through run_menu on string streams.

#include "tmbs/menu/menu.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::menu::session_testing {

struct Session {
  int status;
  std::string out;
  std::string err;
};

inline Session run(const std::string& input, bool interactive, bool pauses = false,
                   const Platform& config = default_platform()) {
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream err;
  MenuOptions options{.config = config, .pauses = pauses, .interactive = interactive};
  const int status = run_menu(in, out, err, options);
  return {status, out.str(), err.str()};
}

inline int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

}  // namespace tmbs::menu::session_testing
