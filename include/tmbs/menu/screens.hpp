#pragma once
/// \file
/// The screens of the TMBS_KINEMATICS menu (report Appendix B, D; README "The menu"): each
/// function prints one screen or prompt, with the original's labels (OCR damage repaired) and
/// FORTRAN-style fixed formats. No computation happens here beyond formatting.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::menu::screens {

/// A top view of six joints as lines of text: an O at each joint placed as the geometry puts
/// it (x to the right, y up), labelled ACT1..ACT6, and the x axis toward the gun.
std::vector<std::string> top_view(const Matrix36d& p_joints, double radius);

/// CONFIG: the top view of the base (the original's ASCII drawing is OCR damaged; this one is
/// drawn from the geometry).
void base_top_view(std::ostream& out, const Geometry& geometry);
/// CONFIG: BASE UNIVERSAL VECTORS (FORMAT 3010: 6X,I1,10X,F15.5,8X,F15.5,8X,F10.3).
void base_vectors(std::ostream& out, const Geometry& geometry);
/// CONFIG: the top view of the platform, drawn from the geometry.
void platform_top_view(std::ostream& out, const Geometry& geometry);
/// CONFIG: PLATFORM UNIVERSAL VECTORS (FORMAT 3014: 6X,I1,12X,F15.5,8X,F15.5,8X,F12.5).
void platform_vectors(std::ostream& out, const Geometry& geometry);

/// The pause prompt's spellings in the listing.
enum class PauseSpelling {
  kCapitals,  ///< HIT RETURN TO CONTINUE
  kTitle,     ///< Hit Return To Continue
  kSentence,  ///< Hit Return to Continue
};
/// One pause prompt of the listing: its spelling and the blank lines its FORMAT gives it.
struct PausePrompt {
  PauseSpelling spelling = PauseSpelling::kCapitals;
  int blank_lines_before = 0;
  int blank_lines_after = 0;
};
/// The pause prompt.
void pause_prompt(std::ostream& out, const PausePrompt& prompt);
/// The PLAY MENU and its prompt "ENTER 1,2,3,4,5 or 6".
void main_menu(std::ostream& out);

/// ASK_ORIENT, first question: the Euler angles.
void ask_orient_angles(std::ostream& out);
/// ASK_ORIENT, second question: the offsets.
void ask_orient_offsets(std::ostream& out);

/// ACTUATOR: SWIVEL POINT VECTORS and ACTUATOR VECTORS - BASE CORDINATES (report Eq 6-8).
void actuator_vectors(std::ostream& out, const ActuatorState& state);

/// Options 1-5: the numbers overflow double precision at this input: nothing is printed.
void overflow(std::ostream& out);

/// Option 1: ACTUATOR LENGTHS, leg command and length (F12.4).
void actuator_lengths(std::ostream& out, const ActuatorState& state,
                      const std::optional<StrokeLimits>& stroke);

/// Option 2: the prompt for the six forces.
void ask_forces(std::ostream& out);
/// Option 2: torque of each actuator, the net torque and force (report Eq 11-15).
void wrench(std::ostream& out, const PlatformWrench& wrench);
/// Option 2: ANGACp(1,k) = TORQUE_k / I_k (F12.8).
void angular_accelerations(std::ostream& out, const Eigen::Vector3d& angular_acceleration_P);

/// Option 3: the prompts for the angular and the linear velocities.
void ask_angular_velocity(std::ostream& out);
void ask_linear_velocity(std::ostream& out);
/// Option 3: ACTUATOR VECTOR, magnitude and unit vector of each actuator (Eq 9, 10).
void actuator_unit_vectors(std::ostream& out, const ActuatorState& state,
                           const std::optional<StrokeLimits>& stroke);
/// Option 3: LINEAR POINT VELOCITIES ON PLATFORM and the actuator velocities (Eq 19, 20).
void point_velocities(std::ostream& out, const ActuatorRates& rates);

/// Option 4: the S matrix (F9.4).
void s_matrix(std::ostream& out, const Matrix6d& S);
/// Option 4: S is singular: no S inverse, D or rates.
void s_singular(std::ostream& out, double condition, double reciprocal_condition);
/// Option 4: the S inverse matrix (F9.4).
void s_inverse_matrix(std::ostream& out, const Matrix6d& S_inv);
/// Option 4: the D matrix (F9.4, widening where D's entries need it).
void d_matrix(std::ostream& out, const Matrix6d& D);
/// The CONTRAVES MENU.
void contraves_menu(std::ostream& out);
/// CONTRAVES (1): the prompt for the six actuator rates.
void ask_actuator_rates(std::ostream& out);
/// CONTRAVES (1): RATES, angular (RAD/SEC) and translational (IN/SEC) (F9.3).
void degree_rates(std::ostream& out, const Vector6d& platform_rates);
/// CONTRAVES (2): the prompts for the angular and the translational rates.
void ask_contraves_angular_rates(std::ostream& out);
void ask_contraves_translational_rates(std::ostream& out);
/// CONTRAVES (2): ACTUATOR RATES, L (i) (F9.2).
void contraves_actuator_rates(std::ostream& out, const Vector6d& length_rate);

/// Option 5: the prompt for the six lengths.
void ask_lengths(std::ostream& out);
/// Option 5: how the iterations are governed.
void ask_iteration_mode(std::ostream& out);
/// Option 5: the prompt for the iteration limit (mode 1).
void ask_iteration_limit(std::ostream& out);
/// Option 5: the prompt for the six epsilons (mode 2).
void ask_epsilon(std::ostream& out);
/// Option 5: an intermediate iterate w of the Newton-Raphson (VERT, not VERT - HGT).
void iterate(std::ostream& out, const Vector6d& w);
/// Option 5, mode 2: one line per element of w whose last step is not below its epsilon.
void exceeded_elements(std::ostream& out, const Vector6d& step, const Vector6d& epsilon);
/// Option 5: the result (ITERATION, lengths, the solve's pose as w with VERT - HGT, the
/// residuals F_i given).
void forward_kinematics_result(std::ostream& out, const Vector6d& length, int iterations,
                               const Pose& pose, const Vector6d& residual);
/// Option 5: a solve that did not end well, in words (singular T, divergence, the cap), after
/// the result.
void forward_kinematics_failure(std::ostream& out, const ForwardKinematicsResult& result,
                                int max_iterations);
/// Option 5, last (a line the original did not have): whether Krawczyk's test certifies the
/// result w (the only pose in a box around it) and how many other real assembly modes the
/// lengths have.
void pose_among_modes(std::ostream& out, const PoseAmongModes& found);

}  // namespace tmbs::menu::screens
