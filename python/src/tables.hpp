// The tables of the tmbs commands (their columns and the cells of each row) as dicts of NumPy
// arrays, and Python arguments as the numbers of the commands' options.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <pybind11/pybind11.h>

#include "tmbs/app/length_limits.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/app/spelling.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::python {

namespace py = pybind11;

/// Collects the rows of a command's table, column by column, without the GIL; then a dict
/// keyed by the column names: float64 arrays for numbers, int64 for integers, bool for
/// true/false and lists of str for words (each cell the value the CSV writer prints).
class TableCollector {
 public:
  explicit TableCollector(std::vector<io::Column> columns);

  /// Appends a row of columns().size() cells (strings are copied).
  void add(const io::Cell* cells);
  void add(const std::vector<io::Cell>& cells) { add(cells.data()); }

  const std::vector<io::Column>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }

  /// The columns as a dict (needs the GIL).
  py::dict to_dict() const;

 private:
  enum class Kind { kNone, kDouble, kInteger, kBool, kText, kMixed };
  using Owned = std::variant<double, long long, bool, std::string>;
  struct Data {
    Kind kind = Kind::kNone;
    std::vector<double> numbers;
    std::vector<long long> integers;
    std::vector<bool> flags;
    std::vector<std::string> texts;
    std::vector<Owned> mixed;  // a column whose cells are not all of one kind
  };
  static void to_mixed(Data& data);
  std::vector<io::Column> columns_;
  std::vector<Data> data_;
  std::size_t rows_ = 0;
};

/// The numbers of `setting`, named as Python spells it (app::Spelling::python(): the keyword
/// argument): a str is read as the command reads the text of the option ("130,190", with its
/// messages); numbers (a sequence or array of `count` of them; `count` 0: any, at most
/// `capacity` read from a str) are taken as they are, each held to the command line's rule
/// (app::check_option_numbers). ValueError naming `function` and the setting when the count is
/// wrong; `given`, when not null, receives the str (empty for numbers).
std::vector<double> option_numbers(const py::handle& value, const char* function,
                                   app::Setting setting, std::size_t count,
                                   std::size_t capacity = 0, std::string* given = nullptr);

/// MIN and MAX (of stroke or force) as option_numbers reads them, with the str they were read
/// from for the messages.
app::GivenPair given_pair(const py::handle& value, const char* function, app::Setting setting);

/// The same two numbers without the str.
std::array<double, 2> number_pair(const py::handle& value, const char* function,
                                  app::Setting setting);

/// Six numbers (a pose, forces, rates) as option_numbers reads them.
Vector6d six_numbers(const py::handle& value, const char* function, app::Setting setting);

/// A degree of freedom and its numbers: a tuple (dof name, numbers...), or a str read as the
/// text of the option with `count` numbers ("Z,1"; ValueError with the command's message, in
/// Python's words, when it does not read). ValueError naming `function` and the setting for
/// another kind of value; the dof and the count of a tuple are checked with the options
/// (app::dof_values).
app::DofValues dof_values(const py::handle& value, const char* function, app::Setting setting,
                          std::size_t count);

}  // namespace tmbs::python
