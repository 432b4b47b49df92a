// Option 5's last line, on the certificate of w and the other real assembly modes: the count
// is "at least N" only where the search was incomplete and found N > 0; an incomplete search
// that found no other mode says so in words, never "at least 0".

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "tmbs/menu/screens.hpp"

namespace tmbs::menu::screens {
namespace {

std::string line_of(AssemblyStatus status, int modes, int other_modes) {
  PoseAmongModes found;
  found.status = status;
  found.modes = modes;
  found.other_modes = other_modes;
  std::ostringstream out;
  pose_among_modes(out, found);
  return out.str();
}

// Without the incomplete-and-none case in pose_among_modes (screens_pose.cpp) the first line
// reads "at least 0 other real assembly modes".
TEST(Option5ModesLine, AnIncompleteSearchThatFoundNoOtherModeSaysSo) {
  const std::string none = line_of(AssemblyStatus::kIncomplete, 1, 0);
  EXPECT_EQ(none.find("at least 0"), std::string::npos) << none;
  EXPECT_NE(none.find("no other real assembly mode found (the search was incomplete: some may "
                      "be missing)"),
            std::string::npos)
      << none;
  const std::string some = line_of(AssemblyStatus::kIncomplete, 3, 2);
  EXPECT_NE(some.find("; at least 2 other real assembly modes\n"), std::string::npos) << some;
  const std::string complete = line_of(AssemblyStatus::kComplete, 2, 1);
  EXPECT_NE(complete.find("; 1 other real assembly mode\n"), std::string::npos) << complete;
  const std::string alone = line_of(AssemblyStatus::kComplete, 1, 0);
  EXPECT_NE(alone.find("; 0 other real assembly modes\n"), std::string::npos) << alone;
}

}  // namespace
}  // namespace tmbs::menu::screens
