// The menu's session: the PLAY MENU loop, how it asks for answers (list-directed reads with
// the original's null answers), its pauses, and what it does with bad input and failed output.

#include <cerrno>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include "listing_arithmetic.hpp"
#include "menu_session.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs::menu::detail {

/// The PLAY MENU until option 6 or the end of input.
int Menu::run() {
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

/// Flushes standard output; a failed write ends the menu (status 2, see run_menu).
void Menu::flush_output() {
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
void Menu::out_of_range(int answer, std::string_view choices, std::string_view name) {
  if (options_.interactive) {
    return;
  }
  bad_input({ReadResult::Kind::kBadInput, reader_.line_number(),
             fmt::format("expected {} for {}, got \"{}\"", choices, name, answer)});
}

/// Reports bad input: at a terminal the question is asked again, from a pipe the menu ends
/// (with the line of the script it read). At a terminal the message waits for the question
/// asked again (show_pending_message): printed now, the screen's blank lines before the
/// question would push it out of sight; and a line number says nothing there.
void Menu::bad_input(const ReadResult& result) {
  flush_output();
  if (!options_.interactive) {
    fmt::print(err_, "tmbs: line {}: {}\n", result.line, result.message);
    err_.flush();
    throw MenuStop{kExitBadInput};
  }
  pending_message_ = fmt::format("tmbs: {}\n", result.message);
  if (++bad_answers_in_a_row_ >= kMaxBadAnswersInARow) {
    show_pending_message();
    fmt::print(err_, "tmbs: {} bad answers in a row: giving up\n", bad_answers_in_a_row_);
    err_.flush();
    throw MenuStop{kExitBadInput};
  }
}

/// The message of the last bad answer at a terminal, after the screen that asks again (so
/// that it stays in sight until the next answer).
void Menu::show_pending_message() {
  if (pending_message_.empty()) {
    return;
  }
  fmt::print(err_, "{}", pending_message_);
  err_.flush();
  pending_message_.clear();
}

void Menu::input_ended(std::string_view waiting_for) {
  flush_output();
  show_pending_message();
  fmt::print(err_, "tmbs: input ended after line {}, in the middle of a task (waiting for {})\n",
             reader_.line_number(), waiting_for);
  err_.flush();
  throw MenuStop{kExitBadInput};
}

/// "HIT RETURN TO CONTINUE": one line, unless --no-pause.
void Menu::pause(const screens::PausePrompt& prompt) {
  if (!options_.pauses) {
    return;
  }
  screens::pause_prompt(out_, prompt);
  flush_output();
  show_pending_message();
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
void Menu::ask_reals(const Prompt& prompt, std::span<double> values,
                     std::span<const RealField> fields, std::string_view waiting_for) {
  for (;;) {
    prompt(out_);
    flush_output();
    show_pending_message();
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

/// Asks for an integer; `check` returns a complaint about an out-of-range answer.
int Menu::ask_integer(const Prompt& prompt, int& value, std::string_view name,
                      std::string_view waiting_for,
                      const std::function<std::optional<std::string>(int)>& check,
                      bool at_main_menu) {
  for (;;) {
    prompt(out_);
    flush_output();
    show_pending_message();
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
void Menu::startup() {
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
Pose Menu::ask_orient() {
  Eigen::Vector3d euler = answers_.pose.head<3>();
  Eigen::Vector3d offset = answers_.pose.tail<3>();
  ask_vector<3>(screens::ask_orient_angles, euler, kEulerFields, "the Euler angles");
  ask_vector<3>(screens::ask_orient_offsets, offset, kOffsetFields, "the offsets");
  answers_.pose << euler, offset;
  return Pose::from_vector(answers_.pose);
}

/// ACTUATOR at a pose, in the listing's arithmetic; nullopt (after saying so) when its numbers
/// overflow.
std::optional<ActuatorState> Menu::actuator(const Pose& pose) {
  ActuatorState state = listing::actuator(geometry(), pose);
  if (!state.length.allFinite() || !state.l_BiPi_B.allFinite()) {
    screens::overflow(out_);
    pause(kOverflowPause);
    return std::nullopt;
  }
  screens::actuator_vectors(out_, state);
  return state;
}

}  // namespace tmbs::menu::detail
