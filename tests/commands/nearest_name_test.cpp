// The suggestion of the command line ("did you mean ...?"): the edit distance and the choice
// of the nearest name.

#include "tmbs/cli/command_line.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace tmbs::cli {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0U);
  EXPECT_EQ(edit_distance("", "pose"), 4U);
  EXPECT_EQ(edit_distance("pose", ""), 4U);
  EXPECT_EQ(edit_distance("lengths", "lengths"), 0U);
  EXPECT_EQ(edit_distance("lenghts", "lengths"), 1U) << "one swap of neighbours";
  EXPECT_EQ(edit_distance("simulat", "simulate"), 1U);
  EXPECT_EQ(edit_distance("wrnch", "wrench"), 1U);
  EXPECT_EQ(edit_distance("hols", "hold"), 1U);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3U);
  EXPECT_EQ(edit_distance("ca", "abc"), 3U) << "optimal string alignment: no edit after a swap";
}

// Properties that hold for any two words: symmetry, the bounds by the lengths, zero only for
// equal words, and the triangle-like bound through a one-letter change.
TEST(EditDistance, IsSymmetricAndBoundedOverRandomWords) {
  const unsigned seed = 1234;
  std::mt19937 random(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::uniform_int_distribution<int> length(0, 9);
  std::uniform_int_distribution<int> letter('a', 'd');
  const auto word = [&] {
    std::string text(static_cast<std::size_t>(length(random)), 'a');
    for (char& c : text) {
      c = static_cast<char>(letter(random));
    }
    return text;
  };
  for (int k = 0; k < 2000; ++k) {
    const std::string a = word();
    const std::string b = word();
    const std::size_t d = edit_distance(a, b);
    ASSERT_EQ(d, edit_distance(b, a)) << a << " " << b;
    ASSERT_LE(d, std::max(a.size(), b.size())) << a << " " << b;
    ASSERT_GE(d, a.size() > b.size() ? a.size() - b.size() : b.size() - a.size());
    ASSERT_EQ(d == 0, a == b) << a << " " << b;
    std::string changed = b + "x";
    ASSERT_LE(edit_distance(a, changed), d + 1) << a << " " << b;
  }
}

TEST(NearestName, PicksTheCloseNameOrNone) {
  const std::vector<std::string> names = {"menu", "lengths",  "wrench", "rates", "jacobian",
                                          "pose", "simulate", "hold",   "help"};
  EXPECT_EQ(nearest_name("lenghts", names), "lengths");
  EXPECT_EQ(nearest_name("LENGTHS", names), "lengths") << "case is ignored";
  EXPECT_EQ(nearest_name("jacobain", names), "jacobian");
  EXPECT_EQ(nearest_name("simul", names), "simulate") << "the one name it begins";
  EXPECT_EQ(nearest_name("hepl", names), "help");
  EXPECT_EQ(nearest_name("hol", names), "hold");
  EXPECT_EQ(nearest_name("xyzzy", names), std::nullopt);
  EXPECT_EQ(nearest_name("ja", names), std::nullopt) << "too short to extend";
  EXPECT_EQ(nearest_name("he", names), std::nullopt) << "two letters: both hold and help";
  EXPECT_EQ(nearest_name("", names), std::nullopt);
  // "pse" is one edit from "pose" only.
  EXPECT_EQ(nearest_name("pse", names), "pose");
}

}  // namespace
}  // namespace tmbs::cli
