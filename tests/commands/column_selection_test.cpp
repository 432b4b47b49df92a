// The choice of a table's columns (--columns, choose_columns) and the names of passed-through
// columns (UniqueColumnNames), as every command uses them.

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/cli/command_support.hpp"

namespace tmbs::cli {
namespace {

const std::vector<io::Column> kColumns = {
    {"label", ""}, {"EUx", "rad"}, {"L1", "in"}, {"L2", "in"}, {"status", ""}};

std::vector<std::size_t> chosen(std::string_view names,
                                io::OutputFormat format = io::OutputFormat::kCsv) {
  const Result<std::vector<std::size_t>> shown = choose_columns("test", names, kColumns, format);
  EXPECT_TRUE(shown) << names << ": " << (shown ? std::string() : shown.message());
  return shown ? *shown : std::vector<std::size_t>{};
}

std::string refused(std::string_view names) {
  const Result<std::vector<std::size_t>> shown =
      choose_columns("test", names, kColumns, io::OutputFormat::kCsv);
  EXPECT_FALSE(shown) << names;
  return shown ? std::string() : shown.message();
}

TEST(ChooseColumns, KeepsTheOrderGivenAndNamesPassThroughColumns) {
  EXPECT_EQ(chosen("L2,L1"), (std::vector<std::size_t>{3, 2}));
  EXPECT_EQ(chosen("status,label"), (std::vector<std::size_t>{4, 0}));
  EXPECT_EQ(chosen(" L1 , EUx"), (std::vector<std::size_t>{2, 1})) << "spaces around names";
}

TEST(ChooseColumns, NoneOrAllIsEveryColumn) {
  EXPECT_TRUE(chosen("").empty());
  EXPECT_TRUE(chosen("all").empty());
  // A terminal default applies to text on a terminal only: this test's output is not one.
  const std::array<std::string_view, 1> terminal = {"L1"};
  const Result<std::vector<std::size_t>> text =
      choose_columns("test", "", kColumns, io::OutputFormat::kText, terminal);
  ASSERT_TRUE(text);
  EXPECT_TRUE(text->empty());
}

TEST(ChooseColumns, RefusesUnknownRepeatedAndEmptyNames) {
  const std::string unknown = refused("L9");
  EXPECT_NE(unknown.find("no column \"L9\""), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("the columns are label, EUx, L1, L2, status"), std::string::npos)
      << unknown;
  EXPECT_NE(refused("eux").find("did you mean \"EUx\"?"), std::string::npos) << "case";
  EXPECT_NE(refused("statu").find("did you mean \"status\"?"), std::string::npos);
  EXPECT_EQ(refused("zzzzzz").find("did you mean"), std::string::npos) << "nothing near";
  EXPECT_NE(refused("L1,L2,L1").find("L1 is named twice"), std::string::npos);
  EXPECT_NE(refused("L1,,L2").find("an empty name"), std::string::npos);
  EXPECT_NE(refused("L1,").find("an empty name"), std::string::npos);
  EXPECT_NE(refused("all,L1").find("all stands alone"), std::string::npos);
}

TEST(UniqueColumnName, PrefixesNamesAlreadyTaken) {
  UniqueColumnNames unique_name(kColumns);
  EXPECT_EQ(unique_name("note"), "note");
  EXPECT_EQ(unique_name("L1"), "in_L1");
  EXPECT_EQ(unique_name("L1"), "in2_L1");
  EXPECT_EQ(unique_name("in_L1"), "in_in_L1");
  EXPECT_EQ(unique_name("in2_L1"), "in_in2_L1") << "a copy's name is taken once given";
  EXPECT_EQ(unique_name("note"), "in_note");
}

}  // namespace
}  // namespace tmbs::cli
