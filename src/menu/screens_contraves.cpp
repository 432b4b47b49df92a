// The screens of option 4: the S, S inverse and D matrices and the CONTRAVES MENU.

#include "tmbs/menu/screens.hpp"

#include <fmt/core.h>
#include <fmt/ostream.h>

#include "screen_format.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/menu/fortran_format.hpp"

namespace tmbs::menu::screens {

using detail::blank_lines;
using detail::matrix_rows;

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

}  // namespace tmbs::menu::screens
