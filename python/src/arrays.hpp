// NumPy arrays of six numbers a row, in and out of the tmbs Python module.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "tmbs/fast/batch.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/platform.hpp"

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

/// The columns of the rows the functions read: a pose, platform rates, accelerations.
inline constexpr std::array<std::string_view, 6> kPoseColumns = {"EUx", "EUy", "EUz",
                                                                 "X",   "Y",   "Z"};
inline constexpr std::array<std::string_view, 6> kRateColumns = {"WX", "WY", "WZ",
                                                                 "VX", "VY", "VZ"};
inline constexpr std::array<std::string_view, 6> kAccelerationColumns = {"WDX", "WDY", "WDZ",
                                                                         "AX",  "AY",  "AZ"};

/// With `degrees`: a new float64 array of the rows of `object` ((N, 6) or (6,)), whose columns
/// are `columns`, with the angular ones (EUx, EUy, EUz; WX, WY, WZ; WDX, WDY, WDZ) from degrees
/// to radians by the conversion of the commands' options (io::option_in_tmbs_units, as
/// --degrees); without: `object` itself. None stays None.
py::object angles_from_degrees(const py::object& object, bool degrees,
                               const std::array<std::string_view, 6>& columns, const char* function,
                               const char* argument);

/// With `degrees`: the angular columns of `array` ((N, 6) or (6,) rows of `columns`, or (N, 3)
/// or (3,) rows of angular quantities alone when `columns` is empty) from radians to degrees by
/// the factor of the commands' output (io::angle_output_scale); without: unchanged.
void angles_to_degrees(py::array_t<double>& array, bool degrees,
                       std::span<const std::string_view> columns);

/// The platform argument: None is the report's TMBS.
const Platform& platform_or_default(const py::object& platform);

}  // namespace tmbs::python
