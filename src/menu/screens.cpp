// The menu's screens shared by every option: CONFIG's top views and joint vectors, the pauses,
// the PLAY MENU, ASK_ORIENT and ACTUATOR's vectors.

#include "tmbs/menu/screens.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include "screen_format.hpp"
#include "tmbs/menu/fortran_format.hpp"

namespace tmbs::menu::screens {

using detail::actuator_row;
using detail::blank_lines;
using detail::print_lines;

std::vector<std::string> top_view(const Matrix36d& p_joints, double radius) {
  // The drawing: columns are x, two characters per row of y (a character cell is about twice
  // as tall as wide). The circle of `radius` spans 20 columns and 10 rows from the centre.
  constexpr int kHalfColumns = 20;
  constexpr int kHalfRows = 10;
  constexpr int kMargin = 8;  // room for a label left of the leftmost joints
  constexpr int kWidth = 2 * kHalfColumns + 2 * kMargin + 20;
  std::vector<std::string> grid(2 * kHalfRows + 1, std::string(kWidth, ' '));
  const int centre_col = kMargin + kHalfColumns;
  const double scale = radius > 0.0 ? 1.0 / radius : 0.0;
  auto column_of = [&](double x) {
    return centre_col +
           static_cast<int>(std::lround(std::clamp(x * scale, -1.2, 1.2) * kHalfColumns));
  };
  auto row_of = [&](double y) {
    return kHalfRows - static_cast<int>(std::lround(std::clamp(y * scale, -1.0, 1.0) * kHalfRows));
  };
  auto put = [&](int row, int col, const std::string& text) {
    if (row < 0 || row >= static_cast<int>(grid.size())) {
      return;
    }
    for (std::size_t k = 0; k < text.size(); ++k) {
      const int c = col + static_cast<int>(k);
      if (c >= 0 && c < kWidth) {
        grid[static_cast<std::size_t>(row)][static_cast<std::size_t>(c)] = text[k];
      }
    }
  };
  // The x axis from the centre toward the gun (0 deg).
  put(kHalfRows, centre_col, "+" + std::string(kHalfColumns - 2, '-') + "> X (GUN) 0 DEG");
  for (int i = 0; i < kActuatorCount; ++i) {
    const double x = p_joints(0, i);
    const double y = p_joints(1, i);
    // The label goes on the far side from the joint's nearest neighbour (its pair).
    int nearest = -1;
    double nearest_distance = std::numeric_limits<double>::infinity();
    for (int j = 0; j < kActuatorCount; ++j) {
      const double distance = (p_joints.col(j) - p_joints.col(i)).norm();
      if (j != i && distance < nearest_distance) {
        nearest = j;
        nearest_distance = distance;
      }
    }
    const double dx = nearest >= 0 ? x - p_joints(0, nearest) : x;
    const bool label_right = std::abs(dx) * scale > 0.01 ? dx > 0.0 : x >= 0.0;
    const int row = row_of(y);
    const int col = column_of(x);
    const std::string label = fmt::format("ACT{}", i + 1);
    if (label_right) {
      put(row, col, "O " + label);
    } else {
      put(row, col - static_cast<int>(label.size()) - 1, label + " O");
    }
  }
  for (std::string& line : grid) {
    line.erase(line.find_last_not_of(' ') + 1);
  }
  return grid;
}

void base_top_view(std::ostream& out, const Geometry& geometry) {
  out << " TOP VIEW OF BASE\n \"O\" represents swivel point\n\n";  // FORMAT 669
  print_lines(out, top_view(geometry.p_BoBi_B, geometry.p_BoBi_B.col(0).norm()));
}

void base_vectors(std::ostream& out, const Geometry& geometry) {
  blank_lines(out, 7);  // FORMAT 3000: (///////,...
  out << " ********** BASE UNIVERSAL VECTORS **********\n\n";
  fmt::print(out, " RADIUS = {} IN\n\n", format_f(geometry.p_BoBi_B.col(0).norm(), 6, 2));
  out << "                                  VECTOR COMPONENTS\n";
  out << " ACTUATOR        -------X-------        -------Y-------        ----Z-----\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, "      {}          {}        {}        {}\n", i + 1,
               format_f(geometry.p_BoBi_B(0, i), 15, 5), format_f(geometry.p_BoBi_B(1, i), 15, 5),
               format_f(geometry.p_BoBi_B(2, i), 10, 3));
  }
}

void platform_top_view(std::ostream& out, const Geometry& geometry) {
  out << " TOP VIEW OF PLATFORM\n \"O\" represents swivel point\n\n";  // FORMAT 667
  print_lines(out, top_view(geometry.p_PoPi_P, geometry.p_PoPi_P.col(0).norm()));
}

void platform_vectors(std::ostream& out, const Geometry& geometry) {
  // FORMAT 3011: (///////,'*****',/,' ** PLATFORM ... **',//,' RADIUS = ',F6.2,' IN',//,35X,
  // 'VECTOR COMPONENTS',/,' ACTUATOR',10X,'---X---',10X,'---Y---',10X,'---Z---')
  blank_lines(out, 7);
  out << "*****************************\n";
  out << " ********** PLATFORM UNIVERSAL VECTORS **********\n\n";
  fmt::print(out, " RADIUS = {} IN\n\n", format_f(geometry.p_PoPi_P.col(0).norm(), 6, 2));
  out << std::string(35, ' ') << "VECTOR COMPONENTS\n";
  out << " ACTUATOR" << std::string(10, ' ') << "-------X-------" << std::string(10, ' ')
      << "-------Y-------" << std::string(10, ' ') << "------Z-----\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, "      {}            {}        {}        {}\n", i + 1,
               format_f(geometry.p_PoPi_P(0, i), 15, 5), format_f(geometry.p_PoPi_P(1, i), 15, 5),
               format_f(geometry.p_PoPi_P(2, i), 12, 5));
  }
}

void pause_prompt(std::ostream& out, const PausePrompt& prompt) {
  blank_lines(out, prompt.blank_lines_before);
  switch (prompt.spelling) {
    case PauseSpelling::kCapitals:
      out << " HIT RETURN TO CONTINUE\n";
      break;
    case PauseSpelling::kTitle:
      out << " Hit Return To Continue\n";
      break;
    case PauseSpelling::kSentence:
      out << " Hit Return to Continue\n";
      break;
  }
  blank_lines(out, prompt.blank_lines_after);
}

void main_menu(std::ostream& out) {
  blank_lines(out, 35);  // FORMAT 1998: 35 slashes clear the screen
  out << " This program is written strictly to play with the kinematics of the TMBS.\n"
         " Once every part of this program is correct it will eventually lead\n"
         " into a ACSL simulation for a complete TMBS model\n"
         "\n"
         " ********** PLAY MENU **********\n"
         "\n"
         " (1) Given the six degress of freedom\n"
         "     What are the actuator lengths ?\n"
         "\n"
         " (2) Given the six degress of freedom and the six actuator FORCES\n"
         "     What are the net TORQUE and FORCE on the platform?\n"
         "\n"
         " (3) Given the six degrees of freedom and the six degrees in rates\n"
         "     What are the actuator velocities?\n"
         "\n"
         " (4) CONTRAVES NOTES (S and D matrix)\n"
         "\n"
         " (5) Given actuator lengths what are the six degrees?\n"
         "\n"
         " (6) Stop Quit\n"
         "\n"  // FORMAT 14: (/,' ENTER 1,2,3,4,5 or 6 ')
         " ENTER 1,2,3,4,5 or 6\n";
}

void ask_orient_angles(std::ostream& out) {
  blank_lines(out, 8);  // FORMAT 3025
  out << " Enter command EUx, EUy, EUz (In rads)?\n X, Y, Z rotations repectively\n";
}

void ask_orient_offsets(std::ostream& out) {
  blank_lines(out, 8);  // FORMAT 3027
  out << " Enter F/A, S/S, VERT (In inches)?\n X, Y, Z respectively\n";
}

void actuator_vectors(std::ostream& out, const ActuatorState& state) {
  blank_lines(out, 6);  // FORMAT 12: (//////,'  SWIVEL POINT VECTORS ',' (Base ...)',///)
  out << "  SWIVEL POINT VECTORS  (Base cordinate origin to platfrom swivel)\n";
  blank_lines(out, 3);
  for (int i = 0; i < kActuatorCount; ++i) {
    actuator_row(out, i + 1, state.p_BoPi_B.col(i));
  }
  blank_lines(out, 6);  // FORMAT 645: (//////,' ACTUATOR VECTORS - BASE CORDINATES',///)
  out << " ACTUATOR VECTORS - BASE CORDINATES\n";
  blank_lines(out, 3);
  for (int i = 0; i < kActuatorCount; ++i) {
    actuator_row(out, i + 1, state.l_BiPi_B.col(i));
  }
}

void overflow(std::ostream& out) {
  out << "\n THE NUMBERS OVERFLOW AT THIS INPUT: an answer is too large for double\n"
         " precision arithmetic, so there is nothing to print for it.\n";
}

}  // namespace tmbs::menu::screens
