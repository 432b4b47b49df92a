// The tables of the tmbs commands as dicts of NumPy arrays.

#include "tables.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "tmbs/app/option_numbers.hpp"
#include "tmbs/io/numbers.hpp"

namespace tmbs::python {

TableCollector::TableCollector(std::vector<io::Column> columns)
    : columns_(std::move(columns)), data_(columns_.size()) {}

void TableCollector::to_mixed(Data& data) {
  if (data.kind == Kind::kMixed) {
    return;
  }
  for (const double v : data.numbers) {
    data.mixed.emplace_back(v);
  }
  for (const long long v : data.integers) {
    data.mixed.emplace_back(v);
  }
  for (const bool v : data.flags) {
    data.mixed.emplace_back(v);
  }
  for (std::string& v : data.texts) {
    data.mixed.emplace_back(std::move(v));
  }
  data.numbers.clear();
  data.integers.clear();
  data.flags.clear();
  data.texts.clear();
  data.kind = Kind::kMixed;
}

void TableCollector::add(const io::Cell* cells) {
  for (std::size_t k = 0; k < data_.size(); ++k) {
    Data& data = data_[k];
    const io::Cell& given = cells[k];
    // A cell without a value by design (io::NoValue: an empty CSV field) is NaN in a column of
    // numbers and "" in a column of words, as a CSV reader takes an empty field.
    const bool no_value = std::holds_alternative<io::NoValue>(given);
    const io::Cell cell = !no_value ? given
                          : data.kind == Kind::kText
                              ? io::Cell(std::string_view())
                              : io::Cell(std::numeric_limits<double>::quiet_NaN());
    const Kind kind = std::holds_alternative<double>(cell)      ? Kind::kDouble
                      : std::holds_alternative<long long>(cell) ? Kind::kInteger
                      : std::holds_alternative<bool>(cell)      ? Kind::kBool
                                                                : Kind::kText;
    if (data.kind == Kind::kNone) {
      data.kind = kind;
    } else if (data.kind != kind) {
      to_mixed(data);
    }
    switch (data.kind) {
      case Kind::kDouble:
        data.numbers.push_back(std::get<double>(cell) * columns_[k].scale);  // [deg] columns
        break;
      case Kind::kInteger:
        data.integers.push_back(std::get<long long>(cell));
        break;
      case Kind::kBool:
        data.flags.push_back(std::get<bool>(cell));
        break;
      case Kind::kText:
        data.texts.emplace_back(std::get<std::string_view>(cell));
        break;
      default:
        std::visit(
            [&data](const auto& value) {
              using Value = std::decay_t<decltype(value)>;
              if constexpr (std::is_same_v<Value, std::string_view>) {
                data.mixed.emplace_back(std::string(value));
              } else if constexpr (std::is_same_v<Value, io::NoValue>) {
                data.mixed.emplace_back(std::string());  // (never: NoValue became NaN or "")
              } else {
                data.mixed.emplace_back(value);
              }
            },
            cell);
        break;
    }
  }
  ++rows_;
}

namespace {

template <typename T, typename Source>
py::array_t<T> to_array(const Source& values) {
  py::array_t<T> array(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

}  // namespace

py::dict TableCollector::to_dict() const {
  py::dict out;
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const Data& data = data_[k];
    const py::str name(columns_[k].name);
    switch (data.kind) {
      case Kind::kNone:
      case Kind::kDouble:
        out[name] = to_array<double>(data.numbers);
        break;
      case Kind::kInteger:
        out[name] = to_array<std::int64_t>(data.integers);
        break;
      case Kind::kBool:
        out[name] = to_array<bool>(data.flags);
        break;
      case Kind::kText:
        out[name] = py::cast(data.texts);
        break;
      case Kind::kMixed: {
        py::list list;
        for (const Owned& value : data.mixed) {
          std::visit([&list](const auto& v) { list.append(py::cast(v)); }, value);
        }
        out[name] = list;
        break;
      }
    }
  }
  return out;
}

std::vector<double> option_numbers(const py::handle& value, const char* function,
                                   app::Setting setting, std::size_t count, std::size_t capacity,
                                   std::string* given) {
  const std::string_view argument = app::Spelling::python().name(setting);
  std::vector<double> values;
  if (py::isinstance<py::str>(value)) {
    const auto text = value.cast<std::string>();
    if (given != nullptr) {
      *given = text;
    }
    if (count > 0) {
      values.resize(count);
      if (auto parsed = io::parse_values(text, argument, values); !parsed) {
        throw py::value_error(fmt::format("tmbs.{}: {}", function, parsed.message()));
      }
      return values;
    }
    // One place more than `capacity`, so that too many are counted and refused.
    values.resize(capacity + 1);
    const Result<std::size_t> read = io::parse_number_list(text, argument, values);
    if (!read) {
      throw py::value_error(fmt::format("tmbs.{}: {}", function, read.message()));
    }
    values.resize(std::min(*read, values.size()));
    return values;
  }
  const auto numbers = py::array_t<double, py::array::forcecast>::ensure(value);
  if (!numbers || numbers.ndim() > 1 ||
      (count > 0 && static_cast<std::size_t>(numbers.size()) != count)) {
    PyErr_Clear();
    if (count == 0) {
      throw py::value_error(
          fmt::format("tmbs.{}: {} must be numbers (or the option's text)", function, argument));
    }
    throw py::value_error(fmt::format("tmbs.{}: {} must be {} number{} (or the option's text)",
                                      function, argument, count, count == 1 ? "" : "s"));
  }
  for (py::ssize_t k = 0; k < numbers.size(); ++k) {
    values.push_back(numbers.at(k));
  }
  if (auto readable = app::check_option_numbers(values, argument); !readable) {
    throw py::value_error(fmt::format("tmbs.{}: {}", function, readable.message()));
  }
  return values;
}

app::GivenPair given_pair(const py::handle& value, const char* function, app::Setting setting) {
  app::GivenPair pair;
  const std::vector<double> values = option_numbers(value, function, setting, 2, 0, &pair.given);
  pair.values = {values[0], values[1]};
  return pair;
}

std::array<double, 2> number_pair(const py::handle& value, const char* function,
                                  app::Setting setting) {
  return given_pair(value, function, setting).values;
}

Vector6d six_numbers(const py::handle& value, const char* function, app::Setting setting) {
  const std::vector<double> values = option_numbers(value, function, setting, 6);
  return Eigen::Map<const Vector6d>(values.data());
}

app::DofValues dof_values(const py::handle& value, const char* function, app::Setting setting,
                          std::size_t count) {
  const std::string_view argument = app::Spelling::python().name(setting);
  if (py::isinstance<py::str>(value)) {
    Result<app::DofValues> read = app::read_dof_values(value.cast<std::string>(), argument, count);
    if (!read) {
      throw py::value_error(fmt::format("tmbs.{}: {}", function, read.message()));
    }
    return std::move(*read);
  }
  if (!py::isinstance<py::sequence>(value) || py::len(value) < 1 ||
      !py::isinstance<py::str>(value[py::int_(0)])) {
    throw py::value_error(fmt::format(
        "tmbs.{}: {} must be (DOF, numbers...) with DOF one of \"EUx\", \"EUy\", \"EUz\", \"X\", "
        "\"Y\", \"Z\" (or the option's text \"DOF,...\")",
        function, argument));
  }
  const auto items = py::reinterpret_borrow<py::sequence>(value);
  app::DofValues given{items[0].cast<std::string>(), {}};
  for (std::size_t k = 1; k < items.size(); ++k) {
    try {
      given.values.push_back(items[k].cast<double>());
    } catch (const py::cast_error&) {
      throw py::value_error(fmt::format("tmbs.{}: {}[{}] must be a number", function, argument, k));
    }
  }
  return given;
}

}  // namespace tmbs::python
