// The tables of the tmbs commands (their columns and the cells of each row) as dicts of NumPy
// arrays, and Python arguments as the text of the commands' options.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include <pybind11/pybind11.h>

#include "tmbs/io/table_writer.hpp"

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

/// An option's value as the command reads it: a str is passed as given (the command's own
/// syntax, e.g. "130,190"); numbers (a sequence or array of `count` of them) are written in
/// shortest round-trip form separated by commas, so that the command reads the same doubles.
/// ValueError naming `function` and `argument` when the count is wrong (`count` 0: any).
std::string option_text(const py::handle& value, const char* function, const char* argument,
                        std::size_t count);

/// "DOF,NUMBER,...": a str as given, or a tuple (dof name, numbers...) written so.
std::string dof_option_text(const py::handle& value, const char* function, const char* argument);

}  // namespace tmbs::python
