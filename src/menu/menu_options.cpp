// The menu's options 1 to 5, each one task of the original program (report Appendix B):
// actuator lengths, the net force and torque, actuator rates, S and D with the CONTRAVES
// menu, and the pose from lengths by Newton-Raphson (with tmbs's line on its certificate and
// the other real assembly modes). The numbers are the listing's arithmetic
// (listing_arithmetic.hpp), so that they print the listing's digits.

#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>

#include "listing_arithmetic.hpp"
#include "menu_session.hpp"
#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"

namespace tmbs::menu::detail {

/// Option 1: actuator lengths at a pose (report section 5.3, Eq 6-9).
void Menu::option_lengths() {
  const std::optional<ActuatorState> state = actuator(ask_orient());
  if (!state) {
    return;
  }
  screens::actuator_lengths(out_, *state, geometry().stroke);
  pause({PauseSpelling::kCapitals, 1, 0});  // FORMAT 892
}

/// Option 2: net torque and force of six actuator forces (report section 5.4, Eq 11-15).
void Menu::option_wrench() {
  const Pose pose = ask_orient();
  ask_vector<6>(screens::ask_forces, answers_.force, kForceFields, "the six actuator forces");
  const std::optional<ActuatorState> state = actuator(pose);
  if (!state) {
    return;
  }
  const PlatformWrench result = listing::wrench(geometry(), *state, answers_.force);
  if (!result.torque_P.allFinite() || !result.net_torque_P.allFinite() ||
      !result.net_force_B.allFinite()) {
    screens::overflow(out_);
    pause(kOverflowPause);
    return;
  }
  screens::wrench(out_, result);            // the menu program does not subtract the weight
  pause({PauseSpelling::kCapitals, 2, 0});  // FORMAT 444
  screens::angular_accelerations(out_, listing::angular_accelerations(result, mass().inertia_P));
}

/// Option 3: actuator rates from the platform rates (report section 5.5, Eq 16-20).
void Menu::option_rates() {
  const Pose pose = ask_orient();
  ask_vector<3>(screens::ask_angular_velocity, answers_.agvlp, kAngularVelocityFields,
                "the angular velocities");
  answers_.angvlp = answers_.agvlp;  // ANGVLp(IACT,k) = AGVLp k for every actuator
  ask_vector<3>(screens::ask_linear_velocity, answers_.v_BPo_B, kLinearVelocityFields,
                "the linear velocities");
  // At an overflow both of the option's pauses are kept, so that a script stays aligned.
  const std::optional<ActuatorState> state = actuator(pose);
  if (!state) {
    pause(kOverflowPause);
    return;
  }
  const ActuatorRates rates = listing::rates(geometry(), *state, answers_.angvlp, answers_.v_BPo_B);
  if (!rates.v_BPi_B.allFinite() || !rates.length_rate.allFinite()) {
    screens::overflow(out_);
    pause(kOverflowPause);
    pause(kOverflowPause);
    return;
  }
  screens::actuator_unit_vectors(out_, *state, geometry().stroke);
  pause({PauseSpelling::kTitle, 2, 0});  // FORMAT 404
  screens::point_velocities(out_, rates);
  pause({PauseSpelling::kCapitals, 0, 0});  // FORMAT 4507
}

/// Option 4: S, S inverse, D and the CONTRAVES MENU (report sections 5.6, 5.7, Eq 21-43).
void Menu::option_contraves() {
  const Pose pose = ask_orient();
  const std::optional<ActuatorState> state = actuator(pose);
  if (!state) {
    return;
  }
  // SMATRIX, INVERSE_MATRIX and DMATRIX as the listing computes them. tmbs refuses S^-1 where
  // S is singular: a zero pivot (the listing's TINY) or a reciprocal condition below
  // kMinReciprocalCondition.
  const Matrix6d S = listing::smatrix(geometry(), pose, *state);
  screens::s_matrix(out_, S);
  pause({PauseSpelling::kSentence, 2, 0});  // FORMAT 21
  const listing::Inverse S_inv = listing::inverse_matrix(S);
  const double rcond = reciprocal_condition(S);
  if (S_inv.zero_pivot || !(rcond >= kMinReciprocalCondition) || !S_inv.inverse.allFinite()) {
    screens::s_singular(out_, condition_number(S), rcond);
    pause(kOverflowPause);
    return;
  }
  screens::s_inverse_matrix(out_, S_inv.inverse);
  pause({PauseSpelling::kCapitals, 2, 0});  // FORMAT 669 of SMATRIX
  screens::d_matrix(out_, listing::dmatrix(S_inv.inverse, mass().inertia_P, mass().mass_menu));
  pause({PauseSpelling::kSentence, 2, 0});  // FORMAT 700
  for (;;) {
    const int choice =
        ask_integer(screens::contraves_menu, answers_.contraves_choice, "the CONTRAVES menu choice",
                    "the CONTRAVES menu choice", nullptr);
    if (choice == 3) {
      return;
    }
    if (choice == 1) {
      ask_vector<6>(screens::ask_actuator_rates, answers_.ld, kActuatorRateFields,
                    "the six actuator rates");
      const Vector6d platform_rates = listing::degree_rates(S_inv.inverse, answers_.ld);
      answers_.angvlp = platform_rates.head<3>();  // ANGVLp(IACT,k) = RATE(k)
      if (platform_rates.allFinite()) {
        screens::degree_rates(out_, platform_rates);
      } else {
        screens::overflow(out_);
      }
      pause({PauseSpelling::kSentence, 1, 0});  // FORMAT 40
    } else if (choice == 2) {
      ask_vector<3>(screens::ask_contraves_angular_rates, answers_.angvlp, kAngularVelocityFields,
                    "the angular rates");
      ask_vector<3>(screens::ask_contraves_translational_rates, answers_.v_BPo_B,
                    kLinearVelocityFields, "the translational rates");
      Vector6d platform_rates;
      platform_rates << answers_.angvlp, answers_.v_BPo_B;
      answers_.ld = listing::actuator_rates(S, platform_rates);  // RATES
      if (answers_.ld.allFinite()) {
        screens::contraves_actuator_rates(out_, answers_.ld);
      } else {
        screens::overflow(out_);
      }
      pause({PauseSpelling::kTitle, 2, 0});  // FORMAT 778
    } else {
      out_of_range(choice, "1, 2 or 3", "the CONTRAVES menu choice");
      // At a terminal, as in the original: no GOTO follows the two IF blocks, so any other
      // answer falls through to label 3000, option 5.
      option_forward_kinematics();
      return;
    }
  }
}

/// Option 5: pose from actuator lengths by Newton-Raphson (report section 5.8, Eq 45-76).
void Menu::option_forward_kinematics() {
  ask_vector<6>(screens::ask_lengths, answers_.length, kLengthFields, "the six actuator lengths");
  int mode = 0;
  while (mode != 1 && mode != 2) {  // a terminal asks again, as the original (GOTO 3067)
    mode = ask_integer(screens::ask_iteration_mode, answers_.iteration_mode,
                       "how the iterations are governed", "1 or 2", nullptr);
    if (mode != 1 && mode != 2) {
      out_of_range(mode, "1 or 2", "how the iterations are governed");
    }
  }
  listing::SolveRules rules;
  if (mode == 1) {
    // ITERATION starts at 1 and is compared with ITERLM (.LE.) after each update: a limit of
    // N makes N + 1 updates, a limit of 0 one.
    rules.iteration_limit = ask_integer(
        screens::ask_iteration_limit, answers_.iteration_limit, "the limit on iterations",
        "the limit on iterations", [](int answer) -> std::optional<std::string> {
          if (answer < 0 || answer > kMaxIterationLimit) {
            return fmt::format("expected a limit on iterations from 0 to {}, got \"{}\"",
                               kMaxIterationLimit, answer);
          }
          return std::nullopt;
        });
  } else {
    rules.tolerance_mode = true;
    ask_vector<6>(screens::ask_epsilon, answers_.epsilon, kEpsilonFields, "the six epsilons");
    rules.epsilon = answers_.epsilon;
    rules.iteration_cap = options_.tolerance_iteration_cap;
  }
  const listing::TMatrix first =
      listing::tmatrix(geometry(), answers_.length, listing::initial_guess(answers_.length));
  if (!first.Fi.allFinite() || !first.T.allFinite()) {
    screens::overflow(out_);  // |L|^2 beyond double precision: no Newton-Raphson at all
    pause(kOverflowPause);
    return;
  }
  // The Newton-Raphson as the listing iterates it, always with at least one update (even from
  // lengths never answered, zero), stopping where the listing would go on without end or from
  // a zero pivot.
  const listing::Solve solve = listing::solve(geometry(), answers_.length, rules);
  // The trace as the listing prints it: after update n (n = 1, 2, ...) in mode 2 one line
  // per element of w that moved by its epsilon or more, then, unless the iteration ends
  // there, the new w. The last iterate is the result's.
  const int updates = solve.iterations;
  for (int n = 1; n <= updates; ++n) {
    const auto k = static_cast<std::size_t>(n);
    if (mode == 2) {
      screens::exceeded_elements(out_, solve.iterates[k] - solve.iterates[k - 1], rules.epsilon);
    }
    if (n < updates) {
      screens::iterate(out_, solve.iterates[k]);
    }
  }
  ForwardKinematicsResult result;
  result.status = solve.status;
  result.iterations = updates;
  result.w = solve.iterates.back();
  result.pose = pose_from_unknowns(geometry(), result.w);
  if (result.status == Status::kOk && !(result.w(5) > 0.0)) {
    result.status = Status::kBelowBase;  // the mirror image of a pose across the base plane
  }
  // Fi as TMATRIX left it: at the iterate the last update started from (the listing does not
  // recompute it before the results), or at the printed w when the next update was not made.
  screens::forward_kinematics_result(out_, answers_.length, updates, result.pose, solve.Fi);
  screens::forward_kinematics_failure(out_, result, rules.iteration_cap);
  // tmbs's line after the original's screens: the certificate of w and the other real modes
  // (the start system of the geometry is built at the first option 5).
  if (!assembly_solver_) {
    assembly_solver_ = std::make_shared<const AssemblySolver>(geometry());
  }
  screens::pose_among_modes(out_,
                            tmbs::pose_among_modes(*assembly_solver_, answers_.length, result.w));
  pause({PauseSpelling::kCapitals, 0, 0});  // FORMAT 3047
}

}  // namespace tmbs::menu::detail
