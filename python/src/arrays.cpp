// NumPy arrays of six numbers a row, in and out of the tmbs Python module.

#include "arrays.hpp"

#include <algorithm>
#include <cstdint>

#include <fmt/format.h>

#include "tmbs/io/units.hpp"

namespace tmbs::python {

namespace {

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t k = 0; k < array.ndim(); ++k) {
    text += (k == 0 ? "" : ", ") + std::to_string(array.shape(k));
  }
  return text + (array.ndim() == 1 ? ",)" : ")");
}

/// Whether a float64 array's numbers lie at multiples of 8 bytes (data and strides).
bool aligned(const py::array& array) {
  constexpr auto kDouble = static_cast<py::ssize_t>(sizeof(double));
  if (reinterpret_cast<std::uintptr_t>(array.data()) % alignof(double) != 0) {
    return false;
  }
  for (py::ssize_t k = 0; k < array.ndim(); ++k) {
    if (array.strides(k) % kDouble != 0) {
      return false;
    }
  }
  return true;
}

}  // namespace

Rows6::Rows6(const py::handle& object, const char* function, const char* argument) {
  if (py::isinstance<py::array>(object)) {
    auto given = py::reinterpret_borrow<py::array>(object);
    const char kind = given.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
      throw py::type_error(fmt::format("tmbs.{}: {} must hold real numbers (float64), got dtype {}",
                                       function, argument, std::string(py::str(given.dtype()))));
    }
    array_ = given.dtype().is(py::dtype::of<double>())
                 ? given
                 : py::array(py::array_t<double, py::array::forcecast>::ensure(given));
    if (!aligned(array_)) {
      // Numbers at addresses or strides that are not multiples of 8 bytes (a view into a
      // byte buffer): one aligned copy, by NumPy.
      array_ = py::module_::import("numpy").attr("require")(array_, "float64", "CA");
    }
  } else {
    auto converted = py::array_t<double, py::array::forcecast>::ensure(object);
    if (!converted) {
      PyErr_Clear();
      throw py::type_error(fmt::format(
          "tmbs.{}: {} must be an array of real numbers of shape (N, 6) or (6,), got {}", function,
          argument, std::string(py::str(py::type::of(object).attr("__name__")))));
    }
    array_ = converted;
  }
  constexpr auto kDouble = static_cast<py::ssize_t>(sizeof(double));
  if (array_.ndim() == 1 && array_.shape(0) == 6) {
    single_ = true;
    rows_ = 1;
    row_stride_ = 0;
    column_stride_ = array_.strides(0) / kDouble;
  } else if (array_.ndim() == 2 && array_.shape(1) == 6) {
    rows_ = array_.shape(0);
    row_stride_ = array_.strides(0) / kDouble;
    column_stride_ = array_.strides(1) / kDouble;
  } else {
    throw py::value_error(fmt::format("tmbs.{}: {} must have shape (N, 6) or (6,), got {}",
                                      function, argument, shape_text(array_)));
  }
  data_ = static_cast<const double*>(array_.data());
}

py::object angles_from_degrees(const py::object& object, bool degrees,
                               const std::array<std::string_view, 6>& columns, const char* function,
                               const char* argument) {
  if (!degrees || object.is_none()) {
    return object;
  }
  const Rows6 rows(object, function, argument);
  py::array_t<double> out = new_rows(rows.rows(), 6, rows.single());
  double* data = out.mutable_data();
  for (py::ssize_t n = 0; n < rows.rows(); ++n) {
    const std::span<double, 6> row(data + n * 6, 6);
    const Vector6d given = rows.row(n);
    std::copy(given.begin(), given.end(), row.begin());
    io::option_in_tmbs_units(row, columns, true, argument);
  }
  return out;
}

void angles_to_degrees(py::array_t<double>& array, bool degrees,
                       std::span<const std::string_view> columns) {
  if (!degrees) {
    return;
  }
  const double scale = io::angle_output_scale(true);
  const py::ssize_t width = array.ndim() == 0 ? 1 : array.shape(array.ndim() - 1);
  double* data = array.mutable_data();
  for (py::ssize_t k = 0; k < array.size(); ++k) {
    const auto column = static_cast<std::size_t>(k % width);
    if (columns.empty() || io::is_angular(io::quantity_of_column(columns[column]))) {
      data[k] *= scale;
    }
  }
}

py::array_t<double> new_rows(py::ssize_t rows, py::ssize_t columns, bool single) {
  if (single) {
    return py::array_t<double>(columns);
  }
  return py::array_t<double>({rows, columns});
}

const Platform& platform_or_default(const py::object& platform) {
  static const Platform kDefault = default_platform();
  if (platform.is_none()) {
    return kDefault;
  }
  return platform.cast<const Platform&>();
}

}  // namespace tmbs::python
