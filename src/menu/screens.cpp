#include "tmbs/menu/screens.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include "tmbs/jacobian.hpp"
#include "tmbs/menu/fortran_format.hpp"

namespace tmbs::menu::screens {
namespace {

void print_lines(std::ostream& out, const std::vector<std::string>& lines) {
  for (const std::string& line : lines) {
    out << line << '\n';
  }
}

/// Six F9.4 columns separated by 3X, as the S, S inverse and D matrices print (FORMAT 17,
/// 40, 1726), each row followed by a blank line as the original's trailing slash gives.
void matrix_rows(std::ostream& out, const Matrix6d& matrix) {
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
std::string three_f12_4(const Eigen::Vector3d& v) {
  return fmt::format("{}   {}   {}", format_f(v.x(), 12, 4), format_f(v.y(), 12, 4),
                     format_f(v.z(), 12, 4));
}

}  // namespace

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
  out << "\n TOP VIEW OF BASE\n \"O\" represents swivel point\n\n";
  print_lines(out, top_view(geometry.p_BoBi_B, geometry.p_BoBi_B.col(0).norm()));
  out << '\n';
}

void base_vectors(std::ostream& out, const Geometry& geometry) {
  out << "\n ********** BASE UNIVERSAL VECTORS **********\n\n";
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
  out << "\n TOP VIEW OF PLATFORM\n \"O\" represents swivel point\n\n";
  print_lines(out, top_view(geometry.p_PoPi_P, geometry.p_PoPi_P.col(0).norm()));
  out << '\n';
}

void platform_vectors(std::ostream& out, const Geometry& geometry) {
  out << "\n ********** PLATFORM UNIVERSAL VECTORS **********\n\n";
  fmt::print(out, " RADIUS = {} IN\n\n", format_f(geometry.p_PoPi_P.col(0).norm(), 6, 2));
  out << "                                    VECTOR COMPONENTS\n";
  out << " ACTUATOR          -------X-------        -------Y-------        ------Z-----\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, "      {}            {}        {}        {}\n", i + 1,
               format_f(geometry.p_PoPi_P(0, i), 15, 5), format_f(geometry.p_PoPi_P(1, i), 15, 5),
               format_f(geometry.p_PoPi_P(2, i), 12, 5));
  }
}

void pause_prompt(std::ostream& out) { out << "\n HIT RETURN TO CONTINUE\n"; }

void main_menu(std::ostream& out) {
  out << "\n\n"
         " This program is written strictly to play with the kinematics of the TMBS.\n"
         " Once every part of this program is correct it will eventually lead into a\n"
         " ACSL simulation for a complete TMBS model.\n"
         "\n"
         " ********** PLAY MENU **********\n"
         " (1) Given the six degrees of freedom\n"
         "     What are the actuator lengths ?\n"
         " (2) Given the six degrees of freedom and the six actuator FORCES\n"
         "     What are the net TORQUE and FORCE on the platform?\n"
         " (3) Given the six degrees of freedom and the six degrees in rates\n"
         "     What are the actuator velocities?\n"
         " (4) CONTRAVES NOTES (S and D matrix)\n"
         " (5) Given actuator lengths what are the six degrees?\n"
         " (6) Stop Quit\n"
         "\n"
         " ENTER 1,2,3,4,5 or 6\n";
}

void ask_orient_angles(std::ostream& out) {
  out << "\n Enter command EUx, EUy, EUz (In rads)?\n X, Y, Z rotations respectively\n";
}

void ask_orient_offsets(std::ostream& out) {
  out << "\n Enter F/A, S/S, VERT (in inches)?\n X, Y, Z respectively\n";
}

void actuator_vectors(std::ostream& out, const ActuatorState& state) {
  out << "\n  SWIVEL POINT VECTORS (Base cordinate origin to platform swivel)\n\n";
  out << "                         X              Y              Z\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, " ACTUATOR({})   {}\n", i + 1, three_f12_4(state.p_BoPi_B.col(i)));
  }
  out << "\n  ACTUATOR VECTORS - BASE CORDINATES\n\n";
  out << "                         X              Y              Z\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, " ACTUATOR({})   {}\n", i + 1, three_f12_4(state.l_BiPi_B.col(i)));
  }
}

void overflow(std::ostream& out) {
  out << "\n THE NUMBERS OVERFLOW AT THIS INPUT: an answer is too large for double\n"
         " precision arithmetic, so there is nothing to print for it.\n";
}

void actuator_lengths(std::ostream& out, const ActuatorState& state) {
  out << "\n ***** ACTUATOR LENGTHS *****\n\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, " ACTUATOR LEG COMMAND L{} = {}    LENGTH= {}\n", i + 1,
               format_f(state.leg_command(i), 12, 4), format_f(state.length(i), 12, 4));
  }
}

void ask_forces(std::ostream& out) {
  out << "\n Enter the 6 actuator FORCES separated by commas for actuator 1,2,3,4,5,6\n";
}

void wrench(std::ostream& out, const PlatformWrench& wrench) {
  out << '\n';
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, " TORQUE FROM ACT{}  X= {} Y= {} Z= {}\n", i + 1,
               format_f(wrench.torque_P(0, i), 12, 4), format_f(wrench.torque_P(1, i), 12, 4),
               format_f(wrench.torque_P(2, i), 12, 4));
  }
  fmt::print(out, "\n INSTANTANEOUS TORQUE\n (PLATFORM CORDS)\n X= {} Y= {} Z= {}\n",
             format_f(wrench.net_torque_P.x(), 15, 6), format_f(wrench.net_torque_P.y(), 15, 6),
             format_f(wrench.net_torque_P.z(), 15, 6));
  fmt::print(out, "\n INSTANTANEOUS FORCE\n (BASE CORDS)\n X= {} Y= {} Z= {}\n",
             format_f(wrench.net_force_B.x(), 15, 6), format_f(wrench.net_force_B.y(), 15, 6),
             format_f(wrench.net_force_B.z(), 15, 6));
}

void angular_accelerations(std::ostream& out, const Eigen::Vector3d& angular_acceleration_P) {
  out << '\n';
  for (int k = 0; k < 3; ++k) {
    fmt::print(out, " ANGACp(1,{})    {}\n", k + 1, format_f(angular_acceleration_P(k), 12, 8));
  }
}

void ask_angular_velocity(std::ostream& out) {
  out << "\n Enter ANGULAR Velocities /PLATFORM Cordinates (In RAD/s)\n"
         " (x,y, and z Separated by commas)\n";
}

void ask_linear_velocity(std::ostream& out) {
  out << "\n Enter LINEAR Velocities/BASE CORDS (In/s)\n (x,y, and z Separated by commas)\n";
}

void actuator_unit_vectors(std::ostream& out, const ActuatorState& state) {
  out << "\n ACTUATOR VECTOR:\n\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, " ACT {}   MAGNITUDE= {}   ACTUATOR UNIT X= {} Y= {} Z= {}\n", i + 1,
               format_f(state.length(i), 9, 3), format_f(state.u_BiPi_B(0, i), 6, 3),
               format_f(state.u_BiPi_B(1, i), 6, 3), format_f(state.u_BiPi_B(2, i), 6, 3));
  }
}

void point_velocities(std::ostream& out, const ActuatorRates& rates) {
  out << "\n LINEAR POINT VELOCITIES ON PLATFORM\n\n";
  out << "                  SWIVEL POINT VELOCITY (XYZ)                 ACTUATOR VELOCITY\n\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, " ACTUATOR({}){}        {}\n", i + 1, three_f12_4(rates.v_BPi_B.col(i)),
               format_f(rates.length_rate(i), 12, 4));
  }
}

void s_matrix(std::ostream& out, const Matrix6d& S) {
  out << "\n ** S MATRIX **\n\n";
  matrix_rows(out, S);
}

void s_singular(std::ostream& out, double condition, double reciprocal_condition) {
  fmt::print(out,
             "\n THE S MATRIX IS SINGULAR AT THIS POSE (condition number {}, reciprocal\n"
             " condition estimate {} below the limit {}):\n"
             " the platform cannot be held or moved in every direction here, so there is\n"
             " no S inverse, no D matrix and no rates. Back to the main menu.\n",
             format_e(condition, 10, 3), format_e(reciprocal_condition, 10, 3),
             format_e(kMinReciprocalCondition, 10, 3));
}

void s_inverse_matrix(std::ostream& out, const Matrix6d& S_inv) {
  out << "\n ****** S INVERSE MATRIX (Jocobian) ******\n\n";
  matrix_rows(out, S_inv);
}

void d_matrix(std::ostream& out, const Matrix6d& D) {
  out << "\n ****** D-MATRIX ******\n\n";
  matrix_rows(out, D);
}

void contraves_menu(std::ostream& out) {
  out << "\n ** CONTRAVES MENU **\n\n"
         " (1) Given the 6 actuator rates, what are the degree rates?\n"
         "     (Based from S inverse matrix)\n\n"
         " (2) Given the 6 degree rates, what are the 6 actuator rates?\n"
         "     (Based from the S matrix)\n\n"
         " (3) Return to main menu\n";
}

void ask_actuator_rates(std::ostream& out) {
  out << "\n Enter the 6 actuator rates - LD1,LD2,LD3,LD4,LD5,LD6 separated by commas\n";
}

void degree_rates(std::ostream& out, const Vector6d& platform_rates) {
  fmt::print(out,
             "\n  RATES:\n\n ANGULAR RATES:\n\n"
             " X {} RAD/SEC\n Y {} RAD/SEC\n Z {} RAD/SEC\n\n"
             " Trans RATES:\n\n"
             " X {} IN/SEC\n Y {} IN/SEC\n Z {} IN/SEC\n",
             format_f(platform_rates(0), 9, 3), format_f(platform_rates(1), 9, 3),
             format_f(platform_rates(2), 9, 3), format_f(platform_rates(3), 9, 3),
             format_f(platform_rates(4), 9, 3), format_f(platform_rates(5), 9, 3));
}

void ask_contraves_angular_rates(std::ostream& out) {
  out << "\n Enter the 3 angular rates (PLATFORM CORDS) X, Y, Z separated by commas\n";
}

void ask_contraves_translational_rates(std::ostream& out) {
  out << "\n Enter the 3 Translational rates, Base cords, X,Y,Z separated by commas\n";
}

void contraves_actuator_rates(std::ostream& out, const Vector6d& length_rate) {
  out << "\n ACTUATOR RATES:\n\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, " L ({}) = {}\n", i + 1, format_f(length_rate(i), 9, 2));
  }
}

void ask_lengths(std::ostream& out) {
  out << "\n Enter the actuator lengths separated by commas (In Inches)\n"
         " ie 160.,160.,160.,160.,160.,160.\n";
}

void ask_iteration_mode(std::ostream& out) {
  out << "\n Iterations are governed by:\n\n"
         " 1) Number of Iterations\n\n"
         " 2) An Epsilon cost error limit\n\n"
         " Enter 1 or 2\n";
}

void ask_iteration_limit(std::ostream& out, int max_limit) {
  fmt::print(out, "\n Enter limit on iterations (0 to {})\n", max_limit);
}

void ask_epsilon(std::ostream& out) {
  out << "\n Enter Epsilon for each degree of freedom separated by commas\n"
         " (EUx,EUy,EUz,X,Y,Z)\n";
}

void iterate(std::ostream& out, int iteration, const Vector6d& w) {
  if (iteration == 0) {
    std::string header(12, ' ');
    for (const char* name : {"EUx", "EUy", "EUz", "X", "Y", "VERT"}) {
      header += fmt::format("{:>11}", name);
    }
    out << header << '\n';
  }
  std::string text = fmt::format(" Iter {} w=", format_i(iteration, 3));
  for (int k = 0; k < 6; ++k) {
    text += ' ';  // 1X: a value that widens its field never runs into its neighbour
    text += format_f(w(k), 10, 6);
  }
  out << text << '\n';
}

void exceeded_elements(std::ostream& out, int iteration, const Vector6d& step,
                       const Vector6d& epsilon) {
  std::string elements;
  for (int k = 0; k < 6; ++k) {
    if (!(std::abs(step(k)) < epsilon(k))) {
      elements += fmt::format(" {}", k + 1);
    }
  }
  if (elements.empty()) {
    fmt::print(out, " Iter {} every element of w within its epsilon\n", format_i(iteration, 3));
  } else {
    fmt::print(out, " Iter {} element(s) of w exceeded:{}\n", format_i(iteration, 3), elements);
  }
}

void forward_kinematics_result(std::ostream& out, const Geometry& geometry, const Vector6d& length,
                               const ForwardKinematicsResult& result) {
  fmt::print(out, "\n ITERATION = {}\n\n", format_i(result.iterations, 5));
  std::string lengths = " L=  ";
  for (int i = 0; i < 6; ++i) {
    lengths += ' ';
    lengths += format_f(length(i), 11, 4);
  }
  out << lengths << "\n\n";
  out << "              EUx         EUy         EUz          fa          ss    vert-hgt\n";
  const Vector6d dof = pose_from_unknowns(geometry, result.w).to_vector();
  std::string w_line = " w=  ";
  for (int k = 0; k < 6; ++k) {
    w_line += ' ';
    w_line += format_f(dof(k), 11, 6);
  }
  out << w_line << "\n\n";
  std::string residuals = " Fi= ";
  for (int i = 0; i < 6; ++i) {
    residuals += ' ';
    residuals += format_e(result.residual(i), 11, 4);
  }
  out << residuals << '\n';
}

void forward_kinematics_failure(std::ostream& out, const ForwardKinematicsResult& result,
                                int max_iterations) {
  switch (result.status) {
    case Status::kOk:
      return;
    case Status::kSingularMatrix:
      fmt::print(out,
                 "\n THE T MATRIX IS SINGULAR after {} iteration(s): no Newton-Raphson step\n"
                 " can be taken from there. These lengths may not belong to any pose; the\n"
                 " last iterate follows.\n",
                 result.iterations);
      return;
    case Status::kNonFinite:
      fmt::print(out,
                 "\n THE ITERATION DIVERGED after {} iteration(s) (the next iterate is not a\n"
                 " finite number). These lengths may not belong to any pose; the last finite\n"
                 " iterate follows.\n",
                 result.iterations);
      return;
    case Status::kBelowBase:
      fmt::print(out,
                 "\n THE SOLUTION HAS THE PLATFORM BELOW THE BASE (VERT = {:.4f} in) after {}\n"
                 " iteration(s): it is the mirror image of a pose across the base plane, not a\n"
                 " pose of the TMBS. The last iterate follows.\n",
                 result.w(5), result.iterations);
      return;
    case Status::kNotConverged:
      fmt::print(out,
                 "\n THE EPSILON LIMIT WAS NOT MET IN {} ITERATIONS (the most this program\n"
                 " performs). The last iterate follows; it is not converged.\n",
                 max_iterations);
      return;
    default:
      fmt::print(out, "\n THE ITERATION STOPPED: {}. The last iterate follows.\n",
                 describe(result.status));
      return;
  }
}

}  // namespace tmbs::menu::screens
