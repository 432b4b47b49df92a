// The screens of option 5: the questions, the iterates and the result of lengths to pose.

#include "tmbs/menu/screens.hpp"

#include <cmath>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include "screen_format.hpp"
#include "tmbs/menu/fortran_format.hpp"

namespace tmbs::menu::screens {

using detail::blank_lines;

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
                 "\n THE T MATRIX IS SINGULAR at iteration {}: a pivot was zero, and the\n"
                 " listing divides by 1E-20 in its place, so that update, the result above,\n"
                 " is meaningless; tmbs stops there. These lengths may not belong to any pose.\n",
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

void pose_among_modes(std::ostream& out, const PoseAmongModes& found) {
  // FORTRAN-style E format for the box, as Fi's; the angles' half-width is the radius over
  // the largest platform joint radius (README "The menu").
  const std::string certificate =
      found.certificate.certified
          ? fmt::format(" CERTIFIED: one pose in a box of +-{} IN around w",
                        format_e(found.certificate.radius, 7, 1))
          : std::string(" NOT CERTIFIED: no box around w proven to hold exactly one pose");
  std::string modes;
  switch (found.status) {
    case AssemblyStatus::kComplete:
    case AssemblyStatus::kIncomplete: {
      const bool incomplete = found.status == AssemblyStatus::kIncomplete;
      if (found.modes == 0 && !incomplete) {
        modes = "no real assembly mode has these lengths";
      } else if (incomplete && found.other_modes == 0) {
        // "at least 0" says nothing: none found, and the search was incomplete.
        modes =
            "no other real assembly mode found (the search was incomplete: some may be "
            "missing)";
      } else {
        modes = fmt::format("{}{} other real assembly mode{}", incomplete ? "at least " : "",
                            found.other_modes, found.other_modes == 1 ? "" : "s");
      }
      break;
    }
    case AssemblyStatus::kInvalidLengths:
    case AssemblyStatus::kNoStartSystem:
      modes = fmt::format("assembly modes not found ({})", describe(found.status));
      break;
  }
  fmt::print(out, "{}; {}\n", certificate, modes);
}

}  // namespace tmbs::menu::screens
