#include "tmbs/menu/menu.hpp"

#include <array>
#include <exception>
#include <functional>
#include <istream>
#include <optional>
#include <ostream>
#include <span>
#include <string>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include "tmbs/forward_kinematics.hpp"
#include "tmbs/jacobian.hpp"
#include "tmbs/kinematics.hpp"
#include "tmbs/menu/list_directed.hpp"
#include "tmbs/menu/screens.hpp"
#include "tmbs/pose.hpp"
#include "tmbs/statics.hpp"

namespace tmbs::menu {
namespace {

/// Thrown inside the menu to end it with an exit status (end of input, bad input from a pipe).
struct MenuStop {
  int status;
};

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;

using Prompt = std::function<void(std::ostream&)>;

constexpr std::array<RealField, 3> kEulerFields{{{"EUx"}, {"EUy"}, {"EUz"}}};
constexpr std::array<RealField, 3> kOffsetFields{{{"X (F/A)"}, {"Y (S/S)"}, {"Z (VERT)"}}};
constexpr std::array<RealField, 6> kForceFields{{{"Q1"}, {"Q2"}, {"Q3"}, {"Q4"}, {"Q5"}, {"Q6"}}};
constexpr std::array<RealField, 3> kAngularVelocityFields{{{"wx"}, {"wy"}, {"wz"}}};
constexpr std::array<RealField, 3> kLinearVelocityFields{{{"vx"}, {"vy"}, {"vz"}}};
constexpr std::array<RealField, 6> kActuatorRateFields{
    {{"LD1"}, {"LD2"}, {"LD3"}, {"LD4"}, {"LD5"}, {"LD6"}}};
constexpr std::array<RealField, 6> kLengthFields{{{"L1", RealDomain::kPositive},
                                                  {"L2", RealDomain::kPositive},
                                                  {"L3", RealDomain::kPositive},
                                                  {"L4", RealDomain::kPositive},
                                                  {"L5", RealDomain::kPositive},
                                                  {"L6", RealDomain::kPositive}}};
constexpr std::array<RealField, 6> kEpsilonFields{{{"the epsilon of EUx", RealDomain::kPositive},
                                                   {"the epsilon of EUy", RealDomain::kPositive},
                                                   {"the epsilon of EUz", RealDomain::kPositive},
                                                   {"the epsilon of X", RealDomain::kPositive},
                                                   {"the epsilon of Y", RealDomain::kPositive},
                                                   {"the epsilon of Z", RealDomain::kPositive}}};

/// The previous answer to each question: a null value keeps it (zero before any answer).
struct Answers {
  Vector6d pose = Vector6d::Zero();  // EUx, EUy, EUz, X, Y, Z (ASK_ORIENT)
  Vector6d force = Vector6d::Zero();
  Eigen::Vector3d w_BP_P = Eigen::Vector3d::Zero();             // option 3
  Eigen::Vector3d v_BPo_B = Eigen::Vector3d::Zero();            // option 3
  Vector6d length_rate = Vector6d::Zero();                      // CONTRAVES (1)
  Eigen::Vector3d contraves_w_BP_P = Eigen::Vector3d::Zero();   // CONTRAVES (2)
  Eigen::Vector3d contraves_v_BPo_B = Eigen::Vector3d::Zero();  // CONTRAVES (2)
  Vector6d length = Vector6d::Zero();                           // option 5
  Vector6d epsilon = Vector6d::Zero();                          // option 5
  int iteration_limit = 0;
  int menu_choice = 0;
  int contraves_choice = 0;
  int iteration_mode = 0;
};

class Menu {
 public:
  Menu(std::istream& in, std::ostream& out, std::ostream& err, const MenuOptions& options)
      : reader_(in), out_(out), err_(err), options_(options) {}

  /// The PLAY MENU until option 6 or the end of input.
  int run() {
    startup();
    for (;;) {
      const int choice = ask_integer(screens::main_menu, answers_.menu_choice, "the menu choice",
                                     "the menu choice", nullptr, /*at_main_menu=*/true);
      switch (choice) {
        case 1:
          option_lengths();
          break;
        case 2:
          option_wrench();
          break;
        case 3:
          option_rates();
          break;
        case 4:
          option_contraves();
          break;
        case 5:
          option_forward_kinematics();
          break;
        case 6:
          out_.flush();
          return kExitOk;
        default:
          break;  // any other answer shows the menu again
      }
    }
  }

 private:
  const Geometry& geometry() const { return options_.config.geometry; }
  const MassProperties& mass() const { return options_.config.mass; }

  /// Reports bad input: at a terminal the question is asked again, from a pipe the menu ends.
  void bad_input(const ReadResult& result) {
    out_.flush();
    fmt::print(err_, "tmbs: line {}: {}\n", result.line, result.message);
    err_.flush();
    if (!options_.interactive) {
      throw MenuStop{kExitBadInput};
    }
    if (++bad_answers_in_a_row_ >= kMaxBadAnswersInARow) {
      fmt::print(err_, "tmbs: {} bad answers in a row: giving up\n", bad_answers_in_a_row_);
      err_.flush();
      throw MenuStop{kExitBadInput};
    }
  }

  [[noreturn]] void input_ended(std::string_view waiting_for) {
    out_.flush();
    fmt::print(err_, "tmbs: input ended after line {}, in the middle of a task (waiting for {})\n",
               reader_.line_number(), waiting_for);
    err_.flush();
    throw MenuStop{kExitBadInput};
  }

  /// "HIT RETURN TO CONTINUE": one line, unless --no-pause.
  void pause() {
    if (!options_.pauses) {
      return;
    }
    screens::pause_prompt(out_);
    out_.flush();
    const ReadResult result = reader_.read_pause();
    if (result.kind == ReadResult::Kind::kEndOfInput) {
      input_ended("a return at HIT RETURN TO CONTINUE");
    }
    if (!result.ok()) {
      bad_input(result);  // only a line beyond the length cap; a terminal goes on
    }
  }

  /// Asks until the answer is acceptable (or the menu ends).
  void ask_reals(const Prompt& prompt, std::span<double> values, std::span<const RealField> fields,
                 std::string_view waiting_for) {
    for (;;) {
      prompt(out_);
      out_.flush();
      const ReadResult result = reader_.read_reals(values, fields);
      if (result.ok()) {
        bad_answers_in_a_row_ = 0;
        return;
      }
      if (result.kind == ReadResult::Kind::kEndOfInput) {
        input_ended(waiting_for);
      }
      bad_input(result);
    }
  }

  template <int N>
  void ask_vector(const Prompt& prompt, Eigen::Matrix<double, N, 1>& vector,
                  std::span<const RealField> fields, std::string_view waiting_for) {
    ask_reals(prompt, std::span<double>(vector.data(), static_cast<std::size_t>(N)), fields,
              waiting_for);
  }

  /// Asks for an integer; `check` returns a complaint about an out-of-range answer.
  int ask_integer(const Prompt& prompt, int& value, std::string_view name,
                  std::string_view waiting_for,
                  const std::function<std::optional<std::string>(int)>& check,
                  bool at_main_menu = false) {
    for (;;) {
      prompt(out_);
      out_.flush();
      int answer = value;
      ReadResult result = reader_.read_integer(answer, name);
      if (result.kind == ReadResult::Kind::kEndOfInput) {
        if (at_main_menu) {
          throw MenuStop{kExitOk};  // the end of a script at the menu is a normal stop
        }
        input_ended(waiting_for);
      }
      if (result.ok() && check) {
        if (std::optional<std::string> complaint = check(answer)) {
          result = {ReadResult::Kind::kBadInput, reader_.line_number(), *complaint};
        }
      }
      if (result.ok()) {
        bad_answers_in_a_row_ = 0;
        value = answer;
        return answer;
      }
      bad_input(result);
    }
  }

  /// CONFIG: the top views and joint vectors of the base and the platform (section 5.1).
  void startup() {
    screens::base_top_view(out_, geometry());
    pause();
    screens::base_vectors(out_, geometry());
    pause();
    screens::platform_top_view(out_, geometry());
    pause();
    screens::platform_vectors(out_, geometry());
    pause();
  }

  /// ASK_ORIENT, then ACTUATOR (which prints the swivel point and actuator vectors).
  Pose ask_orient() {
    Eigen::Vector3d euler = answers_.pose.head<3>();
    Eigen::Vector3d offset = answers_.pose.tail<3>();
    ask_vector<3>(screens::ask_orient_angles, euler, kEulerFields, "the Euler angles");
    ask_vector<3>(screens::ask_orient_offsets, offset, kOffsetFields, "the offsets");
    answers_.pose << euler, offset;
    return Pose::from_vector(answers_.pose);
  }

  /// ACTUATOR at a pose; nullopt (after saying so) when its numbers overflow.
  std::optional<ActuatorState> actuator(const Pose& pose) {
    ActuatorState state = actuator_state(geometry(), pose);
    if (!state.length.allFinite() || !state.l_BiPi_B.allFinite()) {
      screens::overflow(out_);
      pause();
      return std::nullopt;
    }
    screens::actuator_vectors(out_, state);
    return state;
  }

  /// Option 1: actuator lengths at a pose (report section 5.3, Eq 6-9).
  void option_lengths() {
    const std::optional<ActuatorState> state = actuator(ask_orient());
    if (!state) {
      return;
    }
    screens::actuator_lengths(out_, *state);
    pause();
  }

  /// Option 2: net torque and force of six actuator forces (report section 5.4, Eq 11-15).
  void option_wrench() {
    const Pose pose = ask_orient();
    ask_vector<6>(screens::ask_forces, answers_.force, kForceFields, "the six actuator forces");
    const std::optional<ActuatorState> state = actuator(pose);
    if (!state) {
      return;
    }
    const PlatformWrench result = platform_wrench(geometry(), *state, answers_.force);
    if (!result.torque_P.allFinite() || !result.net_torque_P.allFinite() ||
        !result.net_force_B.allFinite()) {
      screens::overflow(out_);
      pause();
      return;
    }
    screens::wrench(out_, result);  // the menu program does not subtract the weight
    pause();
    screens::angular_accelerations(out_, angular_acceleration_P(result, mass()));
  }

  /// Option 3: actuator rates from the platform rates (report section 5.5, Eq 16-20).
  void option_rates() {
    const Pose pose = ask_orient();
    ask_vector<3>(screens::ask_angular_velocity, answers_.w_BP_P, kAngularVelocityFields,
                  "the angular velocities");
    ask_vector<3>(screens::ask_linear_velocity, answers_.v_BPo_B, kLinearVelocityFields,
                  "the linear velocities");
    const std::optional<ActuatorState> state = actuator(pose);
    if (!state) {
      return;
    }
    const ActuatorRates rates =
        actuator_rates(geometry(), *state, answers_.w_BP_P, answers_.v_BPo_B);
    if (!rates.v_BPi_B.allFinite() || !rates.length_rate.allFinite()) {
      screens::overflow(out_);
      pause();
      return;
    }
    screens::actuator_unit_vectors(out_, *state);
    pause();
    screens::point_velocities(out_, rates);
    pause();
  }

  /// Option 4: S, S inverse, D and the CONTRAVES MENU (report sections 5.6, 5.7, Eq 21-43).
  void option_contraves() {
    const std::optional<ActuatorState> state = actuator(ask_orient());
    if (!state) {
      return;
    }
    const RateMatrices matrices =
        rate_matrices(geometry(), *state, mass().inertia_P, mass().mass_menu);
    screens::s_matrix(out_, matrices.S);
    pause();
    if (matrices.status != Status::kOk) {
      screens::s_singular(out_, condition_number(matrices.S), matrices.reciprocal_condition);
      pause();
      return;
    }
    screens::s_inverse_matrix(out_, matrices.S_inv);
    pause();
    screens::d_matrix(out_, matrices.D);
    pause();
    for (;;) {
      const int choice =
          ask_integer(screens::contraves_menu, answers_.contraves_choice,
                      "the CONTRAVES menu choice", "the CONTRAVES menu choice", nullptr);
      if (choice == 3) {
        return;
      }
      if (choice == 1) {
        ask_vector<6>(screens::ask_actuator_rates, answers_.length_rate, kActuatorRateFields,
                      "the six actuator rates");
        const Vector6d platform_rates =
            platform_rates_from_actuator_rates(matrices.S_inv, answers_.length_rate);
        if (platform_rates.allFinite()) {
          screens::degree_rates(out_, platform_rates);
        } else {
          screens::overflow(out_);
        }
        pause();
      } else if (choice == 2) {
        ask_vector<3>(screens::ask_contraves_angular_rates, answers_.contraves_w_BP_P,
                      kAngularVelocityFields, "the angular rates");
        ask_vector<3>(screens::ask_contraves_translational_rates, answers_.contraves_v_BPo_B,
                      kLinearVelocityFields, "the translational rates");
        Vector6d platform_rates;
        platform_rates << answers_.contraves_w_BP_P, answers_.contraves_v_BPo_B;
        const Vector6d length_rate = actuator_rates_from_platform_rates(matrices.S, platform_rates);
        if (length_rate.allFinite()) {
          screens::contraves_actuator_rates(out_, length_rate);
        } else {
          screens::overflow(out_);
        }
        pause();
      }
    }
  }

  /// Option 5: pose from actuator lengths by Newton-Raphson (report section 5.8, Eq 45-76).
  void option_forward_kinematics() {
    ask_vector<6>(screens::ask_lengths, answers_.length, kLengthFields, "the six actuator lengths");
    int mode = 0;
    while (mode != 1 && mode != 2) {  // anything else asks again
      mode = ask_integer(screens::ask_iteration_mode, answers_.iteration_mode,
                         "how the iterations are governed", "1 or 2", nullptr);
    }
    ForwardKinematicsOptions solve_options;
    solve_options.record_iterates = true;
    if (mode == 1) {
      solve_options.mode = IterationMode::kFixedCount;
      solve_options.iteration_count = ask_integer(
          [](std::ostream& out) { screens::ask_iteration_limit(out, kMaxIterationLimit); },
          answers_.iteration_limit, "the limit on iterations", "the limit on iterations",
          [](int limit) -> std::optional<std::string> {
            if (limit < 0 || limit > kMaxIterationLimit) {
              return fmt::format("expected a limit on iterations from 0 to {}, got \"{}\"",
                                 kMaxIterationLimit, limit);
            }
            return std::nullopt;
          });
    } else {
      solve_options.mode = IterationMode::kTolerance;
      ask_vector<6>(screens::ask_epsilon, answers_.epsilon, kEpsilonFields, "the six epsilons");
      solve_options.epsilon = answers_.epsilon;
      solve_options.max_iterations = options_.tolerance_iteration_cap;
    }
    if (!length_residuals(geometry(), original_initial_guess(answers_.length), answers_.length)
             .allFinite()) {
      screens::overflow(out_);  // |L|^2 beyond double precision: no Newton-Raphson at all
      pause();
      return;
    }
    const ForwardKinematicsResult result =
        solve_forward_kinematics(geometry(), answers_.length, solve_options);
    out_ << '\n';
    for (std::size_t n = 0; n < result.iterates.size(); ++n) {
      const int iteration = static_cast<int>(n);
      screens::iterate(out_, iteration, result.iterates[n]);
      if (mode == 2 && n > 0) {
        screens::exceeded_elements(out_, iteration, result.iterates[n] - result.iterates[n - 1],
                                   solve_options.epsilon);
      }
    }
    screens::forward_kinematics_failure(out_, result, solve_options.max_iterations);
    screens::forward_kinematics_result(out_, geometry(), answers_.length, result);
    pause();
  }

  ListDirectedReader reader_;
  std::ostream& out_;
  std::ostream& err_;
  const MenuOptions& options_;
  Answers answers_;
  int bad_answers_in_a_row_ = 0;
};

}  // namespace

int run_menu(std::istream& in, std::ostream& out, std::ostream& err, const MenuOptions& options) {
  MenuOptions checked = options;
  if (checked.tolerance_iteration_cap < 1) {
    checked.tolerance_iteration_cap = kToleranceIterationCap;
  }
  try {
    Menu menu(in, out, err, checked);
    return menu.run();
  } catch (const MenuStop& stop) {
    out.flush();
    return stop.status;
  } catch (const std::exception& error) {
    out.flush();
    fmt::print(err, "tmbs: internal error in the menu: {}\n", error.what());
    return kExitBadInput;
  }
}

}  // namespace tmbs::menu
