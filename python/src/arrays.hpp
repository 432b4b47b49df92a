// NumPy arrays of six numbers a row, in and out of the tmbs Python module.
#pragma once

#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "tmbs/batch.hpp"
#include "tmbs/notation.hpp"
#include "tmbs/platform.hpp"

namespace tmbs::python {

namespace py = pybind11;

/// A read-only view of an (N, 6) or (6,) float64 array, any strides: an aligned float64 ndarray
/// is read in place (C- or F-contiguous or strided, no copy); other real dtypes, sequences and
/// arrays whose numbers are not aligned in memory are converted to an aligned C-contiguous
/// float64 array once. Keeps its data alive; readable without the GIL.
class Rows6 {
 public:
  /// Reads `object`; TypeError or ValueError naming `function` and `argument` when it is not
  /// real numbers of shape (N, 6) or (6,).
  Rows6(const py::handle& object, const char* function, const char* argument);

  py::ssize_t rows() const { return rows_; }
  bool single() const { return single_; }  // given as (6,): results drop the row axis
  /// Row n as a vector.
  Vector6d row(py::ssize_t n) const {
    Vector6d out;
    const double* base = data_ + n * row_stride_;
    for (int j = 0; j < 6; ++j) {
      out(j) = base[j * column_stride_];
    }
    return out;
  }
  /// The rows for the core's batched functions.
  PoseRowsView view() const {
    return {data_, static_cast<std::size_t>(rows_), row_stride_, column_stride_};
  }

 private:
  py::array array_;
  const double* data_ = nullptr;
  py::ssize_t rows_ = 0;
  py::ssize_t row_stride_ = 0;     // [doubles]
  py::ssize_t column_stride_ = 0;  // [doubles]
  bool single_ = false;
};

/// A new C-contiguous float64 array of shape (rows, columns), or (columns,) when `single`.
py::array_t<double> new_rows(py::ssize_t rows, py::ssize_t columns, bool single);

/// With `degrees`: a new float64 array of the rows of `object` ((N, 6) or (6,)) with the first
/// three numbers of each row (EUx, EUy, EUz; WX, WY, WZ; WDX, WDY, WDZ) from degrees to
/// radians; without: `object` itself. None stays None.
py::object angles_from_degrees(const py::object& object, bool degrees, const char* function,
                               const char* argument);

/// The platform argument: None is the report's TMBS.
const Platform& platform_or_default(const py::object& platform);

}  // namespace tmbs::python
