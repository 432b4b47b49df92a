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

/// n empty records: a run of n slashes at the start or the end of a FORMAT, or n + 1 between
/// two items.
void blank_lines(std::ostream& out, int n) {
  for (int k = 0; k < n; ++k) {
    out << '\n';
  }
}

/// One row of an actuator table, FORMAT 669: (' ACTUATOR(',I1,') = ',F12.4,3X,F12.4,3X,F12.4).
void actuator_row(std::ostream& out, int actuator, const Eigen::Vector3d& v) {
  fmt::print(out, " ACTUATOR({}) = {}   {}   {}\n", actuator, format_f(v.x(), 12, 4),
             format_f(v.y(), 12, 4), format_f(v.z(), 12, 4));
}

/// The flag after a length outside the configuration's stroke limits (none without limits).
std::string stroke_flag(const std::optional<StrokeLimits>& stroke, double length) {
  if (!stroke || (length >= stroke->min_length && length <= stroke->max_length)) {
    return {};
  }
  return fmt::format("  OUTSIDE THE STROKE {:.2f} TO {:.2f} IN", stroke->min_length,
                     stroke->max_length);
}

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

void actuator_lengths(std::ostream& out, const ActuatorState& state,
                      const std::optional<StrokeLimits>& stroke) {
  blank_lines(out, 4);  // FORMAT 667: (////,' ***** ACTUATOR LENGTHS *****')
  out << " ***** ACTUATOR LENGTHS *****\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    // FORMAT 1999: (' ACTUATOR LEG COMMAND L',I1,' = ',F12.4,4X,' LENGTH= ',F12.4)
    fmt::print(out, " ACTUATOR LEG COMMAND L{} = {}     LENGTH= {}{}\n", i + 1,
               format_f(state.leg_command(i), 12, 4), format_f(state.length(i), 12, 4),
               stroke_flag(stroke, state.length(i)));
  }
}

void ask_forces(std::ostream& out) {
  blank_lines(out, 2);  // FORMAT 418
  out << " Enter the 6 actuator FORCES separated for actuator 1,2,3,4,5,6\n";
}

void wrench(std::ostream& out, const PlatformWrench& wrench) {
  for (int i = 0; i < kActuatorCount; ++i) {
    // FORMAT 446: (//,' TORQUE FROM ACT',I1,' EUx= ',F12.4,' EUy=',F12.4,' EUz= ',F12.4)
    blank_lines(out, 2);
    fmt::print(out, " TORQUE FROM ACT{} EUx= {} EUy={} EUz= {}\n", i + 1,
               format_f(wrench.torque_P(0, i), 12, 4), format_f(wrench.torque_P(1, i), 12, 4),
               format_f(wrench.torque_P(2, i), 12, 4));
  }
  // FORMAT 444: (//,' INSTANTANIOUS TORQUE ',/,' (PLATFORM CORDS)',/,' X= ',F15.6,...,//,
  // ' INSTANTANIOUS FORCE ',/,' (BASE CORDS)',/,' X= ',F15.6,...,///,' HIT RETURN ...')
  blank_lines(out, 2);
  fmt::print(out, " INSTANTANIOUS TORQUE\n (PLATFORM CORDS)\n X= {} Y= {} Z= {}\n",
             format_f(wrench.net_torque_P.x(), 15, 6), format_f(wrench.net_torque_P.y(), 15, 6),
             format_f(wrench.net_torque_P.z(), 15, 6));
  fmt::print(out, "\n INSTANTANIOUS FORCE\n (BASE CORDS)\n X= {} Y= {} Z= {}\n",
             format_f(wrench.net_force_B.x(), 15, 6), format_f(wrench.net_force_B.y(), 15, 6),
             format_f(wrench.net_force_B.z(), 15, 6));
}

void angular_accelerations(std::ostream& out, const Eigen::Vector3d& angular_acceleration_P) {
  for (int k = 0; k < 3; ++k) {  // FORMAT 789: (' ANGACp(1,',I1,')',4X,F12.8)
    fmt::print(out, " ANGACp(1,{})    {}\n", k + 1, format_f(angular_acceleration_P(k), 12, 8));
  }
}

void ask_angular_velocity(std::ostream& out) {
  blank_lines(out, 2);  // FORMAT 510
  out << " Enter ANGULAR Velocities /PLATFORM Cordinates (In RAD/s)\n"
         " (x,y, and z Separated by commas)\n";
}

void ask_linear_velocity(std::ostream& out) {
  // FORMAT 516: (' Enter LINEAR Velocities/BASE CORDS',/,' (x,y, and z Separated by commas)')
  out << " Enter LINEAR Velocities/BASE CORDS\n (x,y, and z Separated by commas)\n";
}

void actuator_unit_vectors(std::ostream& out, const ActuatorState& state,
                           const std::optional<StrokeLimits>& stroke) {
  blank_lines(out, 4);  // FORMAT 5789: (////,' ACTUATOR VECTOR:',///)
  out << " ACTUATOR VECTOR:\n";
  blank_lines(out, 3);
  for (int i = 0; i < kActuatorCount; ++i) {
    // FORMAT 402: (' ACT ',I1,3X,'MAGNITUDE= ',F9.3,3X,' ACTUATOR UNIT ',' X= ',F6.3,1X,
    // 'Y= ',F6.3,1X,'Z= ',F6.3)
    fmt::print(out, " ACT {}   MAGNITUDE= {}    ACTUATOR UNIT  X= {} Y= {} Z= {}{}\n", i + 1,
               format_f(state.length(i), 9, 3), format_f(state.u_BiPi_B(0, i), 6, 3),
               format_f(state.u_BiPi_B(1, i), 6, 3), format_f(state.u_BiPi_B(2, i), 6, 3),
               stroke_flag(stroke, state.length(i)));
  }
}

void point_velocities(std::ostream& out, const ActuatorRates& rates) {
  // FORMAT 9624: (///////,' LINEAR POINT VELOCITIES',' ON PLATFORM',//,18X,
  // ' SWIVEL POINT VELOCITY (XYZ) ',15X,'ACTUATOR VELOCITY',//)
  blank_lines(out, 7);
  out << " LINEAR POINT VELOCITIES ON PLATFORM\n\n";
  out << std::string(18, ' ') << " SWIVEL POINT VELOCITY (XYZ) " << std::string(15, ' ')
      << "ACTUATOR VELOCITY\n";
  blank_lines(out, 2);
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, " ACTUATOR({}){}        {}\n", i + 1, three_f12_4(rates.v_BPi_B.col(i)),
               format_f(rates.length_rate(i), 12, 4));
  }
}

void s_matrix(std::ostream& out, const Matrix6d& S) {
  blank_lines(out, 12);  // FORMAT 13
  out << " ** S MATRIX **\n";
  blank_lines(out, 3);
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
  blank_lines(out, 2);  // FORMAT 10: (//,' ****** S INVERSE MATRIX (Jocobian)',' ******',/)
  out << " ****** S INVERSE MATRIX (Jocobian) ******\n\n";
  matrix_rows(out, S_inv);
}

void d_matrix(std::ostream& out, const Matrix6d& D) {
  blank_lines(out, 11);  // FORMAT 1723: (///////////,' ****** D-MATRIX ******',///)
  out << " ****** D-MATRIX ******\n";
  blank_lines(out, 3);
  matrix_rows(out, D);
}

void contraves_menu(std::ostream& out) {
  blank_lines(out, 3);  // FORMAT 633: (///,' ** CONTRAVES MENU ** ',////,...,///,' (3) ...')
  out << " ** CONTRAVES MENU **\n\n\n\n"
         " (1) Given the 6 actuator rates, what are the degree rates?\n"
         "     (Based from S inverse matrix)\n\n"
         " (2) Given the 6 degree rates, what are the 6 actuator rates?\n"
         "     (Based from the S matrix)\n\n\n"
         " (3) Return to main menu\n";
}

void ask_actuator_rates(std::ostream& out) {
  blank_lines(out, 3);  // FORMAT 634: (///,' Enter the 6 actuator rates - ',' LD1,...')
  out << " Enter the 6 actuator rates -  LD1,LD2,LD3,LD4,LD5,LD6 separated by commas\n";
}

void degree_rates(std::ostream& out, const Vector6d& platform_rates) {
  blank_lines(out, 7);  // FORMAT 40: (///////,'  RATES: ',//,' ANGULAR RATES:',//,...)
  fmt::print(out,
             "  RATES:\n\n ANGULAR RATES:\n\n"
             " X {} RAD/SEC\n Y {} RAD/SEC\n Z {} RAD/SEC\n\n\n"
             " Trans RATES:\n\n"
             " X {} IN/SEC\n Y {} IN/SEC\n Z {} IN/SEC\n",
             format_f(platform_rates(0), 9, 3), format_f(platform_rates(1), 9, 3),
             format_f(platform_rates(2), 9, 3), format_f(platform_rates(3), 9, 3),
             format_f(platform_rates(4), 9, 3), format_f(platform_rates(5), 9, 3));
}

void ask_contraves_angular_rates(std::ostream& out) {
  blank_lines(out, 3);  // FORMAT 635
  out << " Enter the 3 angular rates (PLATFORM CORDS) X, Y, Z separated by commas\n";
}

void ask_contraves_translational_rates(std::ostream& out) {
  // FORMAT 636: (///,' Enter the 3 Translational rates, ','Base cords',/,' X,Y,Z separated
  // by commas',/)
  blank_lines(out, 3);
  out << " Enter the 3 Translational rates, Base cords\n X,Y,Z separated by commas\n\n";
}

void contraves_actuator_rates(std::ostream& out, const Vector6d& length_rate) {
  blank_lines(out, 9);  // FORMAT 140: (/////////,' ACTUATOR RATES:',///)
  out << " ACTUATOR RATES:\n";
  blank_lines(out, 3);
  for (int i = 0; i < kActuatorCount; ++i) {  // FORMAT 141: (' L (',I1,') = ',F9.2)
    fmt::print(out, " L ({}) = {}\n", i + 1, format_f(length_rate(i), 9, 2));
  }
}

void ask_lengths(std::ostream& out) {
  out << " Enter the actuator lengths separated by commas (In Inches)\n"  // FORMAT 3001
         " ie 160.,160.,160.,160.,160.,160.\n";
}

void ask_iteration_mode(std::ostream& out) {
  out << " Iterations are governed by:\n\n"  // FORMAT 3011
         " 1) Number of Iterations\n\n"
         " 2) An Epsilon cost error limit\n\n\n"
         " Enter 1 or 2\n";
}

void ask_iteration_limit(std::ostream& out) { out << " Enter limit on iterations\n"; }

void ask_epsilon(std::ostream& out) {
  out << " Enter Epsilon for each degree of freedom separated by commas\n"  // FORMAT 3013
         " (EUx,EUy,EUz,X,Y,Z)\n";
}

void iterate(std::ostream& out, const Vector6d& w) {
  std::string text = " w=";
  for (int k = 0; k < 6; ++k) {
    text += ' ';  // 1X: a value that widens its field never runs into its neighbour
    text += format_f(w(k), 10, 6);
  }
  out << text << '\n';
}

void exceeded_elements(std::ostream& out, const Vector6d& step, const Vector6d& epsilon) {
  for (int k = 0; k < 6; ++k) {
    if (!(std::abs(step(k)) < epsilon(k))) {  // IF(ABS(NEXTw(I)-w(I)) .GE. wEPS(I))
      fmt::print(out, " Iteration {} element of w exceeded\n", format_i(k + 1, 1));
    }
  }
}

void forward_kinematics_result(std::ostream& out, const Vector6d& length, int iterations,
                               const Pose& pose, const Vector6d& residual) {
  fmt::print(out, " ITERATION = {}\n\n", format_i(iterations, 5));  // FORMAT 3049
  std::string lengths = " L=  ";
  for (int i = 0; i < 6; ++i) {
    lengths += ' ';
    lengths += format_f(length(i), 11, 4);
  }
  out << lengths << "\n\n";
  out << "              EUx         EUy         EUz          fa          ss    vert-hgt\n";
  const Vector6d dof = pose.to_vector();
  std::string w_line = " w=  ";
  for (int k = 0; k < 6; ++k) {
    w_line += ' ';
    w_line += format_f(dof(k), 11, 6);
  }
  out << w_line << "\n\n";
  std::string residuals = " Fi= ";
  for (int i = 0; i < 6; ++i) {
    residuals += ' ';
    residuals += format_e(residual(i), 11, 4);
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
                 " result above is the last iterate.\n",
                 result.iterations);
      return;
    case Status::kNonFinite:
      fmt::print(out,
                 "\n THE ITERATION DIVERGED after {} iteration(s) (the next iterate is not a\n"
                 " finite number). These lengths may not belong to any pose; the result\n"
                 " above is the last finite iterate.\n",
                 result.iterations);
      return;
    case Status::kBelowBase:
      fmt::print(out,
                 "\n THE SOLUTION HAS THE PLATFORM BELOW THE BASE (VERT = {:.4f} in) after {}\n"
                 " iteration(s): it is the mirror image of a pose across the base plane, not a\n"
                 " pose of the TMBS.\n",
                 result.w(5), result.iterations);
      return;
    case Status::kNotConverged:
      fmt::print(out,
                 "\n THE EPSILON LIMIT WAS NOT MET IN {} ITERATIONS (the most this program\n"
                 " performs). The result above is the last iterate; it is not converged.\n",
                 max_iterations);
      return;
    default:
      fmt::print(out, "\n THE ITERATION STOPPED: {}. The result above is the last iterate.\n",
                 describe(result.status));
      return;
  }
}

}  // namespace tmbs::menu::screens
