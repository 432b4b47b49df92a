#pragma once
// Scripted sessions for the comparison of tmbs's menu with the compiled listing: seeded and
// deterministic (session k of a seed is the same on every machine: its own mt19937_64, whose
// output the standard fixes, and no library distribution). Every option, the CONTRAVES menu,
// null answers (the listing's variables keep their values), repeat counts, values spread over
// several lines, FORTRAN number forms, option 5 in both modes with generated lengths and
// epsilons, and a few answers tmbs refuses.

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "session_writer.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::listing_testing {

/// The generator of session k: what the listing's variables hold, so that null answers keep
/// them; the kinds of poses, forces, rates, lengths and epsilons.
class SessionGenerator {
 public:
  /// `single_precision`: sessions the single-precision listing can run too (no answer tmbs
  /// refuses, no overflow, option 5's limits 3 to 8 and epsilons 0.1 to 0.9, lengths answered).
  SessionGenerator(std::uint64_t seed, int index, bool single_precision = false)
      : w_(seed * std::uint64_t{0x9E3779B97F4A7C15} + static_cast<std::uint64_t>(index)),
        single_precision_(single_precision) {}

  Session make() {
    for (int k = 0; k < 4; ++k) {
      line(w_.pause_line());  // CONFIG's four pauses
    }
    const int tasks = w_.integer(1, 4);
    for (int task = 0; task < tasks; ++task) {
      const double r = w_.uniform();
      if (refuse_ < 0 && !single_precision_ && w_.chance(0.02)) {
        refuse();
        break;
      }
      if (r < 0.14) {
        option1();
      } else if (r < 0.28) {
        option2();
      } else if (r < 0.42) {
        option3();
      } else if (r < 0.62) {
        option4();
      } else {
        option5();
      }
    }
    if (refuse_ < 0 && !single_precision_ && w_.chance(0.04)) {
      refuse();
    }
    menu_choice(6);
    return session_;
  }

  /// The anchors every run has: the cases the deliberate differences need, and the golden
  /// cases' inputs.
  static std::vector<Session> anchors();

 private:
  void line(const std::string& text) { session_.input += text + "\n"; }
  void lines(const std::vector<std::string>& texts) {
    for (const std::string& text : texts) {
      line(text);
    }
  }
  void plan(const std::string& text) {
    session_.plan += (session_.plan.empty() ? "" : "; ") + text;
  }

  /// The menu choice, or a null answer when it repeats the last one.
  void menu_choice(int choice) {
    if (choice == imenu_ && w_.chance(0.3)) {
      line(w_.chance(0.5) ? "," : " ,");
    } else {
      line(w_.integer_text(choice));
    }
    imenu_ = choice;
  }

  /// A read of reals whose new values are `values`; a value equal to the variable's and, at
  /// random, others are left to null answers only where the variable holds it already.
  void reals(std::vector<double>& variables, const std::vector<double>& values) {
    std::vector<bool> keep(values.size(), false);
    for (std::size_t k = 0; k < values.size(); ++k) {
      keep[k] = variables[k] == values[k] && w_.chance(0.6);
    }
    if (!single_precision_ && w_.chance(0.15)) {  // keep one more, whatever it holds
      keep[static_cast<std::size_t>(w_.integer(0, static_cast<int>(values.size()) - 1))] = true;
    }
    if (std::all_of(keep.begin(), keep.end(), [](bool k) { return k; }) && w_.chance(0.5)) {
      keep[0] = false;
    }
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!keep[k]) {
        variables[k] = values[k];
      }
    }
    lines(w_.reals(values, keep));
  }

  double angle() {
    const double r = w_.uniform();
    if (r < 0.35) {
      return 0.0;
    }
    if (r < 0.5) {
      return 0.05 * w_.integer(-8, 8);
    }
    return w_.uniform(-0.4, 0.4);
  }
  double offset() {
    const double r = w_.uniform();
    if (r < 0.35) {
      return 0.0;
    }
    if (r < 0.5) {
      return static_cast<double>(w_.integer(-20, 20));
    }
    if (r < 0.52 && !single_precision_) {
      return w_.uniform(-1.0, 1.0) * 1e8;  // fields of asterisks in the listing
    }
    return w_.uniform(-25.0, 25.0);
  }

  std::vector<double> pose_values() {
    std::vector<double> pose(6);
    const double r = w_.uniform();
    if (r < 0.15) {
      return pose;  // neutral
    }
    if (r < 0.45) {  // one degree of freedom: symmetric poses, zeros whose signs matter
      const int dof = w_.integer(0, 5);
      pose[static_cast<std::size_t>(dof)] = dof < 3 ? angle() : offset();
      return pose;
    }
    for (int k = 0; k < 6; ++k) {
      pose[static_cast<std::size_t>(k)] = k < 3 ? angle() : offset();
    }
    return pose;
  }

  void ask_orient(const std::vector<double>& pose) {
    std::vector<double> euler(pose.begin(), pose.begin() + 3);
    std::vector<double> offsets(pose.begin() + 3, pose.end());
    reals(euler_, euler);
    reals(offsets_, offsets);
  }

  void option1() {
    plan("option 1");
    menu_choice(1);
    ask_orient(pose_values());
    line(w_.pause_line());
  }

  void option2() {
    plan("option 2");
    menu_choice(2);
    ask_orient(pose_values());
    std::vector<double> q(6);
    const double r = w_.uniform();
    for (double& value : q) {
      value = r < 0.3 ? 15735.55 : (r < 0.6 ? 16735.55 : w_.uniform(-5000.0, 30000.0));
    }
    if (r >= 0.3 && r < 0.6) {
      q[5] = 14735.55;  // the report's run
    }
    reals(forces_, q);
    line(w_.pause_line());
  }

  void option3() {
    plan("option 3");
    menu_choice(3);
    ask_orient(pose_values());
    std::vector<double> angular(3);
    std::vector<double> linear(3);
    for (double& value : angular) {
      value = w_.chance(0.4) ? 0.0 : w_.uniform(-1.0, 1.0);
    }
    for (double& value : linear) {
      value = w_.chance(0.4) ? 0.0 : w_.uniform(-10.0, 10.0);
    }
    reals(agvlp_, angular);
    reals(linear_, linear);
    line(w_.pause_line());
    line(w_.pause_line());
  }

  void option4() {
    plan("option 4");
    menu_choice(4);
    std::vector<double> pose = pose_values();
    pose[2] = std::clamp(pose[2], -1.2, 1.2);  // away from the singularity at EUz = 90 deg
    ask_orient(pose);
    for (int k = 0; k < 3; ++k) {
      line(w_.pause_line());  // S, S inverse, D
    }
    const int visits = w_.integer(0, 3);
    for (int v = 0; v < visits; ++v) {
      const int choice = w_.integer(1, 2);
      contraves_choice(choice);
      if (choice == 1) {
        std::vector<double> ld(6);
        for (double& value : ld) {
          value = w_.chance(0.3) ? 0.0 : w_.uniform(-5.0, 5.0);
        }
        reals(ld_, ld);
      } else {
        std::vector<double> angular(3);
        std::vector<double> linear(3);
        for (double& value : angular) {
          value = w_.chance(0.4) ? 0.0 : w_.uniform(-1.0, 1.0);
        }
        for (double& value : linear) {
          value = w_.chance(0.4) ? 0.0 : w_.uniform(-10.0, 10.0);
        }
        reals(angvlp_, angular);
        reals(linear_, linear);
      }
      line(w_.pause_line());
    }
    contraves_choice(3);
  }

  void contraves_choice(int choice) {
    if (choice == ichoice_ && w_.chance(0.3)) {
      line(",");
    } else {
      line(w_.integer_text(choice));
    }
    ichoice_ = choice;
  }

  std::vector<double> lengths_values(std::string& kind);

  void option5();

  void refuse();

  SessionWriter w_;
  bool single_precision_ = false;
  Session session_;
  int imenu_ = 0;
  int ichoice_ = 0;
  int igov_ = 0;
  int iterlm_ = 0;
  int refuse_ = -1;
  std::vector<double> euler_ = std::vector<double>(3, 0.0);
  std::vector<double> offsets_ = std::vector<double>(3, 0.0);
  std::vector<double> forces_ = std::vector<double>(6, 0.0);
  std::vector<double> agvlp_ = std::vector<double>(3, 0.0);
  std::vector<double> angvlp_ = std::vector<double>(3, 0.0);
  std::vector<double> linear_ = std::vector<double>(3, 0.0);
  std::vector<double> ld_ = std::vector<double>(6, 0.0);
  std::vector<double> lengths_ = std::vector<double>(6, 0.0);
  std::vector<double> epsilons_ = std::vector<double>(6, 0.0);
};

inline std::vector<double> SessionGenerator::lengths_values(std::string& kind) {
  std::vector<double> lengths(6);
  const double r = w_.uniform();
  if (r < 0.15) {
    kind = "160";
    std::fill(lengths.begin(), lengths.end(), 160.0);
    return lengths;
  }
  if (r < 0.25) {
    kind = "table 5-2";
    lengths = {136.6019114815, 137.9424687235, 157.9222368633,
               162.7489838512, 186.1055703972, 180.8851625398};
    return lengths;
  }
  Pose pose;
  // (Lengths no pose has make the iteration wander, and single and double precision wander
  // apart: the record of the single-precision build keeps to poses.)
  const int shape = w_.integer(0, single_precision_ ? 1 : 2);
  if (shape == 0) {  // one degree of freedom
    const int dof = w_.integer(0, 5);
    Vector6d dofs = Vector6d::Zero();
    dofs(dof) = dof < 3 ? w_.uniform(-0.3, 0.3) : w_.uniform(-15.0, 15.0);
    pose = Pose::from_vector(dofs);
  } else {
    pose.euler =
        Eigen::Vector3d(w_.uniform(-0.3, 0.3), w_.uniform(-0.3, 0.3), w_.uniform(-0.3, 0.3));
    pose.offset =
        Eigen::Vector3d(w_.uniform(-15.0, 15.0), w_.uniform(-15.0, 15.0), w_.uniform(-20.0, 20.0));
  }
  const Vector6d exact = actuator_lengths(default_platform().geometry, pose);
  const int digits = w_.integer(5, 13);
  kind = shape == 2 ? "perturbed pose" : "pose";
  for (int i = 0; i < 6; ++i) {
    const double perturbation = shape == 2 ? w_.uniform(-3.0, 3.0) : 0.0;
    lengths[static_cast<std::size_t>(i)] =
        std::stod(fmt::format("{:.{}g}", exact(i) + perturbation, digits));
  }
  return lengths;
}

inline void SessionGenerator::option5() {
  session_.uses_option5 = true;
  menu_choice(5);
  std::string kind;
  const bool never_answered =
      std::all_of(lengths_.begin(), lengths_.end(), [](double l) { return l == 0.0; }) &&
      !single_precision_ && w_.chance(0.08);
  if (never_answered) {
    kind = "never answered";
    line(w_.chance(0.5) ? "6*" : ",,,,,,");
  } else {
    reals(lengths_, lengths_values(kind));
  }
  const int mode = w_.integer(1, 2);
  if (mode == igov_ && w_.chance(0.3)) {
    line(",");
  } else {
    line(w_.integer_text(mode));
  }
  igov_ = mode;
  if (mode == 1) {
    const int limit = single_precision_ ? w_.integer(3, 8)
                      : w_.chance(0.1)  ? w_.integer(10, 30)
                                        : w_.integer(0, 6);
    if (limit == iterlm_ && w_.chance(0.5)) {
      line(",");
    } else {
      line(w_.integer_text(limit));
    }
    iterlm_ = limit;
    plan(fmt::format("option 5 ({} lengths, mode 1, limit {})", kind, limit));
  } else {
    const std::array<double, 7> scales{1e-1, 1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 1e-300};
    const int finest = single_precision_ ? 0 : 6;
    std::vector<double> epsilons(6);
    if (w_.chance(0.5)) {
      std::fill(epsilons.begin(), epsilons.end(),
                scales[static_cast<std::size_t>(w_.integer(0, finest))]);
    } else {
      for (double& value : epsilons) {
        value = scales[static_cast<std::size_t>(w_.integer(0, finest))] * w_.uniform(1.0, 9.0);
      }
    }
    reals(epsilons_, epsilons);
    plan(fmt::format("option 5 ({} lengths, mode 2, epsilon {:g})", kind, epsilons[0]));
  }
  line(w_.pause_line());
}

inline void SessionGenerator::refuse() {
  refuse_ = w_.integer(0, 5);
  switch (refuse_) {
    case 0:
      plan("refused menu choice");
      line(w_.chance(0.5) ? "7" : "0");
      break;
    case 1:
      plan("refused length");
      menu_choice(5);
      line("160.,160.,-160.,160.,160.,160.");
      break;
    case 2:
      plan("refused mode");
      menu_choice(5);
      line("6*170");
      line("3");
      break;
    case 3:
      plan("refused limit");
      menu_choice(5);
      line("6*170");
      line("1");
      line(w_.chance(0.5) ? "1001" : "-1");
      break;
    case 4:
      plan("refused angle");
      menu_choice(1);
      line("NaN,0,0");
      break;
    default:
      plan("refused CONTRAVES choice");
      menu_choice(4);
      line("0,0,0");
      line("0,0,0");
      for (int k = 0; k < 3; ++k) {
        line("");
      }
      line("0");
      break;
  }
  for (int k = 0; k < 4; ++k) {
    line("");  // what the listing reads next, until the end of the script
  }
}

inline std::vector<Session> SessionGenerator::anchors() {
  std::vector<Session> sessions;
  const auto with = [&](const std::string& plan, const std::string& tasks) {
    sessions.push_back(Session{"\n\n\n\n" + tasks + "6\n", plan, tasks.starts_with("5")});
  };
  // Each option at the report's roll pose, and the golden cases' option 5.
  with("option 1 at the roll pose", "1\n0.349,0,0\n0,0,0\n\n");
  with("option 2 at the roll pose",
       "2\n0.349,0,0\n0,0,0\n16735.55,16735.55,16735.55,16735.55,16735.55,14735.55\n\n");
  with("option 3 at the roll pose", "3\n0.349,0,0\n0,0,0\n0.1,0,0\n0,0,1\n\n\n");
  with("option 4 at the roll pose",
       "4\n0.349,0,0\n0,0,0\n\n\n\n1\n1,0,0,0,0,0\n\n2\n0,0,0\n"
       ",,1\n\n3\n");
  with("option 5, Table 5-2, mode 2, 1e-300 (the epsilon mode's cap or an exact zero step)",
       "5\n136.6019114815,137.9424687235,157.9222368633,162.7489838512,186.1055703972,"
       "180.8851625398\n2\n6*1e-300\n\n");
  with("option 5, Table 5-2, mode 2, 1e-6",
       "5\n136.6019114815,137.9424687235,157.9222368633,162.7489838512,186.1055703972,"
       "180.8851625398\n2\n6*1e-6\n\n");
  // The deliberate differences.
  with("option 5, lengths never answered, mode 1, limit 0 (singular T, last update)",
       "5\n6*\n1\n0\n\n");
  with("option 5, lengths never answered, mode 2 (singular T)", "5\n,,,,,,\n2\n6*1e-6\n\n");
  with("option 5, 6*10., mode 1, limit 0 (below the base)", "5\n6*10.\n1\n0\n\n");
  with("option 5, 6*10., mode 2 (the epsilon mode's cap)", "5\n6*10.\n2\n6*1e-6\n\n");
  with("option 4 at EUz = 90 deg (singular S)", "4\n0,0,1.5707963267948966\n0,0,0\n\n\n\n3\n");
  with("option 1 at X = 1e200 (overflow)", "1\n0,0,0\n1e200,0,0\n\n");
  with("option 2 with large offsets (fields of asterisks)", "2\n0,0,0.1\n1e7,-2e6,3e5\n6*1000\n\n");
  with("refused menu choice", "7\n\n\n");
  return sessions;
}

}  // namespace tmbs::listing_testing
