#include "tmbs/config/toml_depth.hpp"

#include <gtest/gtest.h>

#include <string>

namespace tmbs::config {
namespace {

std::string dotted(std::size_t parts) {
  std::string key = "a";
  for (std::size_t i = 1; i < parts; ++i) {
    key += ".a";
  }
  return key;
}

TEST(TomlDepth, KeysAndHeadersUpToTheLimitPass) {
  const std::string deepest = dotted(kMaxKeyParts);
  for (const std::string& text : {deepest + " = 1\n", "[" + deepest + "]\n",
                                  "[[" + deepest + "]]\n", "x = {" + deepest + " = 1}\n"}) {
    EXPECT_FALSE(find_too_deep_key(text).has_value()) << text.substr(0, 20);
  }
}

TEST(TomlDepth, OnePartMoreIsFoundOnItsLine) {
  const std::string too_deep = dotted(kMaxKeyParts + 1);
  for (const std::string& text :
       {too_deep + " = 1\n", "[" + too_deep + "]\n", "[[" + too_deep + "]]\n",
        "x = {" + too_deep + " = 1}\n", "x = {a = 1, " + too_deep + " = 1}\n",
        "\"a\"." + dotted(kMaxKeyParts) + " = 1\n"}) {
    EXPECT_EQ(find_too_deep_key("# a comment\nx = 1\n" + text), 3U) << text.substr(0, 20);
  }
}

TEST(TomlDepth, DotsInValuesStringsAndCommentsDoNotCount) {
  const std::string many = dotted(1000);
  std::string numbers = "x = [";
  for (int i = 0; i < 1000; ++i) {
    numbers += "1.5, ";
  }
  numbers += "]\n";
  for (const std::string& text :
       {numbers, "x = \"" + many + "\"\n", "x = '" + many + "'\n",
        "x = \"\"\"\n" + many + "\n\"\"\"\n", "x = '''\n" + many + "\n'''\n", "# " + many + "\n",
        "x = 1.5 # " + many + "\n",
        "x = [{a = 1.5}, {b = 2.5}]\n" + dotted(kMaxKeyParts) + " = 1\n"}) {
    EXPECT_FALSE(find_too_deep_key(text).has_value()) << text.substr(0, 20);
  }
  // The line count goes on through multi-line strings and arrays.
  EXPECT_EQ(find_too_deep_key("x = \"\"\"\n\n\"\"\"\ny = [\n1,\n2]\n" + dotted(kMaxKeyParts + 1) +
                              " = 1\n"),
            7U);
}

TEST(TomlDepth, TheDefaultConfigurationPasses) {
  EXPECT_FALSE(find_too_deep_key("[geometry.joints]\nbase = [[1, 2, 0]]\n[mass]\ng = 386.4\n"));
}

}  // namespace
}  // namespace tmbs::config
