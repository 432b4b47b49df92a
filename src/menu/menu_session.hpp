#pragma once
// The menu's session: the answers it keeps, how it asks and reads them, and its options
// (src/menu/menu_session.cpp: asking and pausing; src/menu/menu_options.cpp: options 1 to 5).
// Not installed: run_menu (tmbs/menu/menu.hpp) is the menu's interface.

#include <array>
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/menu/list_directed.hpp"
#include "tmbs/menu/menu.hpp"
#include "tmbs/menu/screens.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs::menu::detail {
/// Thrown inside the menu to end it with an exit status (end of input, bad input from a pipe).
struct MenuStop {
  int status;
};

/// Thrown when standard output fails (a full disk, a closed stdout, a broken pipe).
struct OutputFailed {
  int error_number;  // errno of the failed write, 0 when unknown
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;

using Prompt = std::function<void(std::ostream&)>;
using screens::PauseSpelling;

/// The pause after tmbs's own messages (overflow, a singular S), as option 1's FORMAT 892.
inline constexpr screens::PausePrompt kOverflowPause{PauseSpelling::kCapitals, 1, 0};

inline constexpr std::array<RealField, 3> kEulerFields{{{"EUx"}, {"EUy"}, {"EUz"}}};
inline constexpr std::array<RealField, 3> kOffsetFields{{{"X (F/A)"}, {"Y (S/S)"}, {"Z (VERT)"}}};
inline constexpr std::array<RealField, 6> kForceFields{
    {{"Q1"}, {"Q2"}, {"Q3"}, {"Q4"}, {"Q5"}, {"Q6"}}};
inline constexpr std::array<RealField, 3> kAngularVelocityFields{{{"wx"}, {"wy"}, {"wz"}}};
inline constexpr std::array<RealField, 3> kLinearVelocityFields{{{"vx"}, {"vy"}, {"vz"}}};
inline constexpr std::array<RealField, 6> kActuatorRateFields{
    {{"LD1"}, {"LD2"}, {"LD3"}, {"LD4"}, {"LD5"}, {"LD6"}}};
inline constexpr std::array<RealField, 6> kLengthFields{{{"L1", RealDomain::kPositive},
                                                         {"L2", RealDomain::kPositive},
                                                         {"L3", RealDomain::kPositive},
                                                         {"L4", RealDomain::kPositive},
                                                         {"L5", RealDomain::kPositive},
                                                         {"L6", RealDomain::kPositive}}};
inline constexpr std::array<RealField, 6> kEpsilonFields{
    {{"the epsilon of EUx", RealDomain::kPositive},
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

/// One run of the menu over its input and output streams.
class Menu {
 public:
  Menu(std::istream& in, std::ostream& out, std::ostream& err, const MenuOptions& options)
      : reader_(in),
        out_(out),
        err_(err),
        options_(options),
        assembly_solver_(options.assembly_solver) {}

  /// The PLAY MENU until option 6 or the end of input.
  int run();

 private:
  const Geometry& geometry() const { return options_.config.geometry; }
  const MassProperties& mass() const { return options_.config.mass; }

  /// Flushes standard output; a failed write ends the menu (status 2, see run_menu).
  void flush_output();

  /// An integer answer outside the choices: from a pipe or a file a bad answer (status 2); at a
  /// terminal nothing is said, and the caller does what the original did.
  void out_of_range(int answer, std::string_view choices, std::string_view name);

  /// Reports bad input: at a terminal the question is asked again (the message shown after
  /// the screen that asks it, without a line number), from a pipe the menu ends.
  void bad_input(const ReadResult& result);

  /// Writes the message of a bad answer at a terminal, if one waits, to stderr.
  void show_pending_message();

  [[noreturn]] void input_ended(std::string_view waiting_for);

  /// "HIT RETURN TO CONTINUE": one line, unless --no-pause.
  void pause(const screens::PausePrompt& prompt);

  /// Asks until the answer is acceptable (or the menu ends).
  void ask_reals(const Prompt& prompt, std::span<double> values, std::span<const RealField> fields,
                 std::string_view waiting_for);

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
                  bool at_main_menu = false);

  /// CONFIG: the top views and joint vectors of the base and the platform (section 5.1).
  void startup();

  /// ASK_ORIENT, then ACTUATOR (which prints the swivel point and actuator vectors).
  Pose ask_orient();

  /// ACTUATOR at a pose, in the listing's arithmetic; nullopt (after saying so) when its numbers
  /// overflow.
  std::optional<ActuatorState> actuator(const Pose& pose);

  /// Option 1: actuator lengths at a pose (report section 5.3, Eq 6-9).
  void option_lengths();

  /// Option 2: net torque and force of six actuator forces (report section 5.4, Eq 11-15).
  void option_wrench();

  /// Option 3: actuator rates from the platform rates (report section 5.5, Eq 16-20).
  void option_rates();

  /// Option 4: S, S inverse, D and the CONTRAVES MENU (report sections 5.6, 5.7, Eq 21-43).
  void option_contraves();

  /// Option 5: pose from actuator lengths by Newton-Raphson (report section 5.8, Eq 45-76).
  void option_forward_kinematics();

  ListDirectedReader reader_;
  std::ostream& out_;
  std::ostream& err_;
  const MenuOptions& options_;
  Answers answers_;
  int bad_answers_in_a_row_ = 0;
  std::string pending_message_;  // a bad answer's message at a terminal, until the next prompt
  bool in_startup_ = true;       // CONFIG's screens, before the first menu
  // Option 5's: the caller's, or built at the first option 5 of the session.
  std::shared_ptr<const AssemblySolver> assembly_solver_;
};

}  // namespace tmbs::menu::detail
