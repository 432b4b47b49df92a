#pragma once
// Formatting shared by the menu's screens (internal to the menu library): blank records, the
// actuator and matrix rows of the listing's FORMATs, the stroke flag.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <Eigen/Core>

#include "tmbs/menu/fortran_format.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::menu::screens::detail {

/// n empty records: a run of n slashes at the start or the end of a FORMAT, or n + 1 between
/// two items.
inline void blank_lines(std::ostream& out, int n) {
  for (int k = 0; k < n; ++k) {
    out << '\n';
  }
}

/// One row of an actuator table, FORMAT 669: (' ACTUATOR(',I1,') = ',F12.4,3X,F12.4,3X,F12.4).
inline void actuator_row(std::ostream& out, int actuator, const Eigen::Vector3d& v) {
  fmt::print(out, " ACTUATOR({}) = {}   {}   {}\n", actuator, format_f(v.x(), 12, 4),
             format_f(v.y(), 12, 4), format_f(v.z(), 12, 4));
}

/// The flag after a length outside the configuration's stroke limits (none without limits).
inline std::string stroke_flag(const std::optional<StrokeLimits>& stroke, double length) {
  if (!stroke || (length >= stroke->min_length && length <= stroke->max_length)) {
    return {};
  }
  return fmt::format("  OUTSIDE THE STROKE {:.2f} TO {:.2f} IN", stroke->min_length,
                     stroke->max_length);
}

inline void print_lines(std::ostream& out, const std::vector<std::string>& lines) {
  for (const std::string& line : lines) {
    out << line << '\n';
  }
}

/// Six F9.4 columns separated by 3X, as the S, S inverse and D matrices print (FORMAT 17,
/// 40, 1726), each row followed by a blank line as the original's trailing slash gives.
inline void matrix_rows(std::ostream& out, const Matrix6d& matrix) {
  for (int row = 0; row < 6; ++row) {
    std::string text = " ";
    for (int col = 0; col < 6; ++col) {
      text += format_f(matrix(row, col), 9, 4);
      if (col < 5) {
        text += "   ";
      }
    }
    out << text << "\n\n";
  }
}

/// Three components of a vector in a row of F12.4 separated by 3X.
inline std::string three_f12_4(const Eigen::Vector3d& v) {
  return fmt::format("{}   {}   {}", format_f(v.x(), 12, 4), format_f(v.y(), 12, 4),
                     format_f(v.z(), 12, 4));
}

}  // namespace tmbs::menu::screens::detail
