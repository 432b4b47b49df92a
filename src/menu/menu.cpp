#include "tmbs/menu/menu.hpp"

#include <array>
#include <cerrno>
#include <cstring>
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

/// Thrown when standard output fails (a full disk, a closed stdout, a broken pipe).
struct OutputFailed {
  int error_number;  // errno of the failed write, 0 when unknown
};

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;

using Prompt = std::function<void(std::ostream&)>;
using screens::PauseSpelling;

/// The pause after tmbs's own messages (overflow, a singular S), as option 1's FORMAT 892.
constexpr screens::PausePrompt kOverflowPause{PauseSpelling::kCapitals, 1, 0};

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

/// The original's variables behind the answers: a null answer keeps a variable's value (zero
/// before any), and several questions share a variable, so a null answer to one keeps what
/// another question or a computation left there (report Appendix B).
struct Answers {
  Vector6d pose = Vector6d::Zero();   // EUy,EUx,EUz,Y,X,Z of ASK_ORIENT, shared by options 1-4
  Vector6d force = Vector6d::Zero();  // Q1..Q6, option 2
  Eigen::Vector3d agvlp = Eigen::Vector3d::Zero();    // AGVLpx..z, read by option 3 only
  Eigen::Vector3d angvlp = Eigen::Vector3d::Zero();   // ANGVLp(1,1..3): option 3 copies AGVLp
                                                      // in, CONTRAVES (1) its angular RATE,
                                                      // CONTRAVES (2) reads it
  Eigen::Vector3d v_BPo_B = Eigen::Vector3d::Zero();  // XVLb,YVLb,ZVLb: option 3, CONTRAVES (2)
  Vector6d ld = Vector6d::Zero();       // LD(1..6): CONTRAVES (1) reads it, RATES (2) overwrites it
  Vector6d length = Vector6d::Zero();   // L(1..6), option 5
  Vector6d epsilon = Vector6d::Zero();  // wEPS(1..6), option 5
  int iteration_limit = 0;              // ITERLM
  int menu_choice = 0;                  // IMENU
  int contraves_choice = 0;             // ICHOICE
  int iteration_mode = 0;               // IGOV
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
          flush_output();
          return kExitOk;
        default:
          // The original shows the menu again (GOTO 2000); from a pipe or a file that would
          // shift every later answer of the script, so there it is a bad answer.
          out_of_range(choice, "1, 2, 3, 4, 5 or 6", "the menu choice");
          break;
      }
    }
  }

 private:
  const Geometry& geometry() const { return options_.config.geometry; }
  const MassProperties& mass() const { return options_.config.mass; }

  /// Flushes standard output; a failed write ends the menu (status 2, see run_menu).
  void flush_output() {
    if (!out_) {
      throw OutputFailed{errno};  // a write of the last screen failed
    }
    errno = 0;
    out_.flush();
    if (!out_) {
      throw OutputFailed{errno};
    }
  }

  /// An integer answer outside the choices: from a pipe or a file a bad answer (status 2); at a
  /// terminal nothing is said, and the caller does what the original did.
  void out_of_range(int answer, std::string_view choices, std::string_view name) {
    if (options_.interactive) {
      return;
    }
    bad_input({ReadResult::Kind::kBadInput, reader_.line_number(),
               fmt::format("expected {} for {}, got \"{}\"", choices, name, answer)});
  }

  /// Reports bad input: at a terminal the question is asked again, from a pipe the menu ends.
  void bad_input(const ReadResult& result) {
    flush_output();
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
    flush_output();
    fmt::print(err_, "tmbs: input ended after line {}, in the middle of a task (waiting for {})\n",
               reader_.line_number(), waiting_for);
    err_.flush();
    throw MenuStop{kExitBadInput};
  }

  /// "HIT RETURN TO CONTINUE": one line, unless --no-pause.
  void pause(const screens::PausePrompt& prompt) {
    if (!options_.pauses) {
      return;
    }
    screens::pause_prompt(out_, prompt);
    flush_output();
    const ReadResult result = reader_.read_pause();
    if (result.kind == ReadResult::Kind::kEndOfInput) {
      if (in_startup_) {
        throw MenuStop{kExitOk};  // before any task: nothing was left unfinished
      }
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
      flush_output();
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
      flush_output();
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
    pause({PauseSpelling::kTitle, 1, 0});  // FORMAT 669
    screens::base_vectors(out_, geometry());
    pause({PauseSpelling::kCapitals, 0, 0});  // FORMAT 3004
    screens::platform_top_view(out_, geometry());
    pause({PauseSpelling::kTitle, 1, 1});  // FORMAT 667
    screens::platform_vectors(out_, geometry());
    pause({PauseSpelling::kCapitals, 0, 0});  // FORMAT 663
    in_startup_ = false;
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
      pause(kOverflowPause);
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
    screens::actuator_lengths(out_, *state, geometry().stroke);
    pause({PauseSpelling::kCapitals, 1, 0});  // FORMAT 892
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
      pause(kOverflowPause);
      return;
    }
    screens::wrench(out_, result);            // the menu program does not subtract the weight
    pause({PauseSpelling::kCapitals, 2, 0});  // FORMAT 444
    screens::angular_accelerations(out_, angular_acceleration_P(result, mass()));
  }

  /// Option 3: actuator rates from the platform rates (report section 5.5, Eq 16-20).
  void option_rates() {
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
    const ActuatorRates rates =
        actuator_rates(geometry(), *state, answers_.angvlp, answers_.v_BPo_B);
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
  void option_contraves() {
    const std::optional<ActuatorState> state = actuator(ask_orient());
    if (!state) {
      return;
    }
    const RateMatrices matrices =
        rate_matrices(geometry(), *state, mass().inertia_P, mass().mass_menu);
    screens::s_matrix(out_, matrices.S);
    pause({PauseSpelling::kSentence, 2, 0});  // FORMAT 21
    if (matrices.status != Status::kOk) {
      screens::s_singular(out_, condition_number(matrices.S), matrices.reciprocal_condition);
      pause(kOverflowPause);
      return;
    }
    screens::s_inverse_matrix(out_, matrices.S_inv);
    pause({PauseSpelling::kCapitals, 2, 0});  // FORMAT 669 of SMATRIX
    screens::d_matrix(out_, matrices.D);
    pause({PauseSpelling::kSentence, 2, 0});  // FORMAT 700
    for (;;) {
      const int choice =
          ask_integer(screens::contraves_menu, answers_.contraves_choice,
                      "the CONTRAVES menu choice", "the CONTRAVES menu choice", nullptr);
      if (choice == 3) {
        return;
      }
      if (choice == 1) {
        ask_vector<6>(screens::ask_actuator_rates, answers_.ld, kActuatorRateFields,
                      "the six actuator rates");
        const Vector6d platform_rates =
            platform_rates_from_actuator_rates(matrices.S_inv, answers_.ld);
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
        answers_.ld = actuator_rates_from_platform_rates(matrices.S, platform_rates);  // RATES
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
  void option_forward_kinematics() {
    ask_vector<6>(screens::ask_lengths, answers_.length, kLengthFields, "the six actuator lengths");
    int mode = 0;
    while (mode != 1 && mode != 2) {  // a terminal asks again, as the original (GOTO 3067)
      mode = ask_integer(screens::ask_iteration_mode, answers_.iteration_mode,
                         "how the iterations are governed", "1 or 2", nullptr);
      if (mode != 1 && mode != 2) {
        out_of_range(mode, "1 or 2", "how the iterations are governed");
      }
    }
    ForwardKinematicsOptions solve_options;
    solve_options.record_iterates = true;
    if (mode == 1) {
      const int limit = ask_integer(
          screens::ask_iteration_limit, answers_.iteration_limit, "the limit on iterations",
          "the limit on iterations", [](int answer) -> std::optional<std::string> {
            if (answer < 0 || answer > kMaxIterationLimit) {
              return fmt::format("expected a limit on iterations from 0 to {}, got \"{}\"",
                                 kMaxIterationLimit, answer);
            }
            return std::nullopt;
          });
      // ITERATION starts at 1 and is compared with ITERLM (.LE.) after each update: a limit of
      // N makes N + 1 updates, a limit of 0 one.
      solve_options.mode = IterationMode::kFixedCount;
      solve_options.iteration_count = limit + 1;
    } else {
      solve_options.mode = IterationMode::kTolerance;
      ask_vector<6>(screens::ask_epsilon, answers_.epsilon, kEpsilonFields, "the six epsilons");
      solve_options.epsilon = answers_.epsilon;
      solve_options.max_iterations = options_.tolerance_iteration_cap;
    }
    if (!length_residuals(geometry(), original_initial_guess(answers_.length), answers_.length)
             .allFinite()) {
      screens::overflow(out_);  // |L|^2 beyond double precision: no Newton-Raphson at all
      pause(kOverflowPause);
      return;
    }
    const ForwardKinematicsResult result =
        solve_forward_kinematics(geometry(), answers_.length, solve_options);
    // The trace as the listing prints it: after update n (n = 1, 2, ...) in mode 2 one line
    // per element of w that moved by its epsilon or more, then, unless the iteration ends
    // there, the new w. The last iterate is the result's.
    const int updates = result.iterations;
    for (int n = 1; n <= updates; ++n) {
      const auto k = static_cast<std::size_t>(n);
      if (mode == 2) {
        screens::exceeded_elements(out_, result.iterates[k] - result.iterates[k - 1],
                                   solve_options.epsilon);
      }
      if (n < updates) {
        screens::iterate(out_, result.iterates[k]);
      }
    }
    // Fi comes from TMATRIX at the iterate the last update started from (the listing does not
    // recompute it before the results); a solve that stopped without updating (a singular T,
    // a non-finite step) last called TMATRIX at the printed w.
    const bool stopped_before_update =
        result.status == Status::kSingularMatrix || result.status == Status::kNonFinite;
    const Vector6d& tmatrix_w = stopped_before_update || updates == 0
                                    ? result.w
                                    : result.iterates[static_cast<std::size_t>(updates - 1)];
    screens::forward_kinematics_result(out_, answers_.length, updates, result.pose,
                                       length_residuals(geometry(), tmatrix_w, answers_.length));
    screens::forward_kinematics_failure(out_, result, solve_options.max_iterations);
    pause({PauseSpelling::kCapitals, 0, 0});  // FORMAT 3047
  }

  ListDirectedReader reader_;
  std::ostream& out_;
  std::ostream& err_;
  const MenuOptions& options_;
  Answers answers_;
  int bad_answers_in_a_row_ = 0;
  bool in_startup_ = true;  // CONFIG's screens, before the first menu
};

/// Passes text on to another stream, showing each run of blank lines as one (--compact): the
/// listing clears the screen with runs of up to 35 empty records.
class BlankLineCollapser : public std::streambuf {
 public:
  explicit BlankLineCollapser(std::ostream& target) : target_(target) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) {
      return traits_type::not_eof(c);
    }
    const char ch = traits_type::to_char_type(c);
    if (ch == '\n') {
      if (++newlines_in_a_row_ > 2) {
        return c;  // a second blank line in a row
      }
    } else {
      newlines_in_a_row_ = 0;
    }
    target_.put(ch);
    return target_ ? c : traits_type::eof();
  }
  int sync() override {
    target_.flush();
    return target_ ? 0 : -1;
  }

 private:
  std::ostream& target_;
  int newlines_in_a_row_ = 1;  // the start counts as the start of a line
};

/// Reports a failed write to standard output; a failed report to stderr is ignored.
int output_failed(std::ostream& err, int error_number) {
  fmt::print(err, "tmbs menu: cannot write the output: {}\n",
             error_number != 0 ? std::strerror(error_number) : "write error");
  err.flush();
  return kExitBadInput;
}

}  // namespace

int run_menu(std::istream& in, std::ostream& out, std::ostream& err, const MenuOptions& options) {
  MenuOptions checked = options;
  if (checked.tolerance_iteration_cap < 1) {
    checked.tolerance_iteration_cap = kToleranceIterationCap;
  }
  BlankLineCollapser collapser(out);
  std::ostream compact_out(&collapser);
  std::ostream& screen = checked.compact ? compact_out : out;
  try {
    Menu menu(in, screen, err, checked);
    return menu.run();
  } catch (const MenuStop& stop) {
    errno = 0;
    screen.flush();
    if (!screen) {
      return output_failed(err, errno);
    }
    return stop.status;
  } catch (const OutputFailed& failure) {
    return output_failed(err, failure.error_number);
  } catch (const std::exception& error) {
    screen.flush();
    fmt::print(err, "tmbs: internal error in the menu: {}\n", error.what());
    return kExitBadInput;
  }
}

}  // namespace tmbs::menu
