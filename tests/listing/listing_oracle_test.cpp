// The menu against the listing itself: the same scripted answers piped into tmbs's menu and into
// PROGRAM TMBS_KINEMATICS rebuilt from the report's OCR (tests/listing/fortran, compiled with
// gfortran in double precision), and the two transcripts compared line for line, allowing the
// deliberate differences of deliberate_differences.hpp and nothing else. Also: CONFIG's joints
// and DCOSD, DSIND to the bit (the default platform is the listing's CONFIG).
//
// TMBS_LISTING_SEED and TMBS_LISTING_SESSIONS change the seed (24) and the number of generated
// sessions (300); a failure names its session, whose input it prints.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "deliberate_differences.hpp"
#include "oracle_process.hpp"
#include "run_tmbs.hpp"
#include "sessions.hpp"
#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/menu/menu.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::listing_testing {
namespace {

std::uint64_t listing_seed() {
  const char* text = std::getenv("TMBS_LISTING_SEED");
  return text != nullptr ? std::stoull(text) : 24;
}

int session_count() {
  const char* text = std::getenv("TMBS_LISTING_SESSIONS");
  return text != nullptr ? std::stoi(text) : 300;
}

/// TMBS_LISTING_DUMP: the session whose input and transcripts are written to the working
/// directory (listing_session.in, .tmbs, .listing), or -1.
int dump_session() {
  const char* text = std::getenv("TMBS_LISTING_DUMP");
  return text != nullptr ? std::stoi(text) : -1;
}

struct PortRun {
  std::string out;
  std::string err;
  int status = -1;
};

/// The menu's options for every session: the report's TMBS, pauses, input from a pipe, and
/// option 5's assembly solver built once.
const menu::MenuOptions& menu_options() {
  static const menu::MenuOptions options = [] {
    menu::MenuOptions built;
    built.config = default_platform();
    built.pauses = true;
    built.interactive = false;
    built.assembly_solver = std::make_shared<const AssemblySolver>(built.config.geometry);
    return built;
  }();
  return options;
}

/// `tmbs menu` in this process: run_menu on the answers, as main runs it from a pipe.
PortRun run_port(const std::string& input) {
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream err;
  PortRun run;
  run.status = menu::run_menu(in, out, err, menu_options());
  run.out = out.str();
  run.err = err.str();
  return run;
}

/// The sessions of a run: the anchors, then the generated ones.
std::vector<Session> all_sessions() {
  std::vector<Session> sessions = SessionGenerator::anchors();
  const std::uint64_t seed = listing_seed();
  for (int k = 0; k < session_count(); ++k) {
    sessions.push_back(SessionGenerator(seed, k).make());
  }
  return sessions;
}

TEST(ListingOracle, TheMenuPrintsWhatTheListingPrints) {
  const std::vector<Session> sessions = all_sessions();
  std::cout << "seed " << listing_seed() << " (TMBS_LISTING_SEED), " << sessions.size()
            << " sessions (" << SessionGenerator::anchors().size() << " anchors)\n";
  const auto start = std::chrono::steady_clock::now();
  std::map<Difference, int> uses;
  int failures = 0;
  std::string failed;
  int port_lines = 0;
  for (std::size_t k = 0; k < sessions.size(); ++k) {
    const Session& session = sessions[k];
    const PortRun port = run_port(session.input);
    // The listing prints at most about 5 times tmbs's lines (option 5's tables): read that
    // much, which also cuts off the epsilon mode that never ends.
    const OracleRun listing =
        run_oracle(TMBS_LISTING_EXECUTABLE, session.input, (64u << 10) + 8 * port.out.size());
    port_lines += static_cast<int>(std::count(port.out.begin(), port.out.end(), '\n'));
    const Comparison comparison =
        compare_transcripts(port.out, port.status, listing.out, listing.cut_off);
    for (const Difference id : comparison.used) {
      ++uses[id];
    }
    // A session tmbs ends normally is one the listing ends normally too, unless tmbs stopped
    // it (then the listing may loop forever, or end at the end of the script).
    const bool stopped = comparison.used.contains(Difference::kToleranceCap) ||
                         comparison.used.contains(Difference::kSingularT) ||
                         comparison.used.contains(Difference::kDiverged) ||
                         comparison.used.contains(Difference::kSingularS) ||
                         comparison.used.contains(Difference::kOverflow) ||
                         comparison.used.contains(Difference::kRefusedAnswer);
    const bool statuses_agree = stopped || (port.status == 0 && listing.status == 0);
    if (dump_session() == static_cast<int>(k)) {
      std::ofstream("listing_session.in") << session.input;
      std::ofstream("listing_session.tmbs") << port.out;
      std::ofstream("listing_session.listing") << listing.out;
    }
    if (!comparison.same || !statuses_agree) {
      ++failures;
      failed += fmt::format(" {}", k);
      if (failures <= 3) {
        ADD_FAILURE() << "session " << k << " (" << session.plan << "), tmbs status " << port.status
                      << ", listing status " << listing.status << "\n"
                      << comparison.report << "tmbs's stderr: " << port.err << "input:\n"
                      << session.input;
      }
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format("{} sessions, {} lines of tmbs's transcripts, in {:.2f} s\n",
                           sessions.size(), port_lines, seconds);
  EXPECT_EQ(failures, 0) << failures << " of " << sessions.size() << " sessions differ:" << failed
                         << " (TMBS_LISTING_DUMP=<session> writes one's transcripts)";
  for (const DeliberateDifference& entry : kDeliberateDifferences) {
    std::cout << fmt::format("  {:28} used by {:4} sessions\n", entry.name, uses[entry.id]);
    if (entry.exercised) {
      EXPECT_GT(uses[entry.id], 0) << "no session reaches \"" << entry.name << "\"";
    }
  }
}

TEST(ListingOracle, TheExecutableFromAPipeIsTheMenuRunHere) {
  // The sessions above run the menu in this process (run_menu, as `tmbs menu` runs it from a
  // pipe); the executable gives the same bytes. Sessions without option 5, whose assembly
  // solver the executable would build at each run (seconds under the sanitizers).
  int compared = 0;
  for (int k = 0; compared < 12 && k < 200; ++k) {
    const Session session = SessionGenerator(listing_seed() + 1, k).make();
    if (session.uses_option5) {
      continue;
    }
    const PortRun here = run_port(session.input);
    const testing::RunResult piped = testing::run_tmbs("menu", session.input);
    EXPECT_EQ(piped.out, here.out) << "session " << k << ":\n" << session.input;
    EXPECT_EQ(piped.err, here.err) << "session " << k;
    EXPECT_EQ(piped.status, here.status) << "session " << k;
    ++compared;
  }
  EXPECT_EQ(compared, 12);
}

TEST(ListingOracle, TheGoldenTranscriptsAreTheListings) {
  // Every golden case of the default menu (no .args: the report's TMBS, pauses, a pipe) is the
  // listing's transcript of its input, apart from the deliberate differences.
  const std::filesystem::path cases = std::filesystem::path(TMBS_SOURCE_DIR) / "tests/golden/cases";
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cases)) {
    const std::filesystem::path in = entry.path();
    if (in.extension() != ".in" ||
        std::filesystem::exists(cases / (in.stem().string() + ".args"))) {
      continue;
    }
    const std::string name = in.stem().string();
    const std::string input = testing::read_file(in.string());
    const std::string expected = testing::read_file((cases / (name + ".out")).string());
    const std::filesystem::path status_file = cases / (name + ".status");
    const int status =
        std::filesystem::exists(status_file) ? std::stoi(testing::read_file(status_file)) : 0;
    const OracleRun listing =
        run_oracle(TMBS_LISTING_EXECUTABLE, input, (64u << 10) + 8 * expected.size());
    const Comparison comparison =
        compare_transcripts(expected, status, listing.out, listing.cut_off);
    EXPECT_TRUE(comparison.same) << name << ": " << comparison.report;
    ++compared;
  }
  EXPECT_GE(compared, 40);
}

/// The numbers of a line (ES26.17 fields).
std::vector<double> numbers_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<double> numbers;
  std::string token;
  while (in >> token) {
    numbers.push_back(std::strtod(token.c_str(), nullptr));
  }
  return numbers;
}

TEST(ListingOracle, TheDefaultPlatformIsConfigToTheBit) {
  std::string angles;
  std::vector<double> arguments;
  SessionWriter random(listing_seed());
  for (int k = 0; k < 2000; ++k) {
    // Whole degrees (the exact special values), the joints' angles, and any angle.
    const double x = k < 40 ? 15.0 * (k - 20) : random.uniform(-800.0, 800.0);
    arguments.push_back(x);
    angles += fmt::format("{}\n", x);
  }
  const OracleRun run = run_oracle(TMBS_LISTING_CONFIG_EXECUTABLE, "\n\n\n\n" + angles);
  ASSERT_EQ(run.status, 0);
  std::istringstream out(run.out);
  std::string line;
  while (std::getline(out, line) && line != " JOINTS") {
  }
  const Geometry tmbs = tmbs_geometry();
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(std::getline(out, line));
    const std::vector<double> base = numbers_of(line);
    ASSERT_EQ(base.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(base[static_cast<std::size_t>(k)], tmbs.p_BoBi_B(k, i)) << "Bb_" << i + 1;
    }
  }
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(std::getline(out, line));
    const std::vector<double> platform = numbers_of(line);
    ASSERT_EQ(platform.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(platform[static_cast<std::size_t>(k)], tmbs.p_PoPi_P(k, i)) << "Pp_" << i + 1;
    }
  }
  ASSERT_TRUE(std::getline(out, line));
  EXPECT_EQ(numbers_of(line).at(0), tmbs.hgt);
  ASSERT_TRUE(std::getline(out, line));
  ASSERT_EQ(line, " DEGREES");
  for (const double x : arguments) {
    ASSERT_TRUE(std::getline(out, line));
    const std::vector<double> values = numbers_of(line);
    ASSERT_EQ(values.size(), 3u);
    ASSERT_EQ(values[0], x);
    EXPECT_EQ(cos_degrees(x), values[1]) << fmt::format("DCOSD({})", x);
    EXPECT_EQ(sin_degrees(x), values[2]) << fmt::format("DSIND({})", x);
    EXPECT_EQ(std::signbit(sin_degrees(x)), std::signbit(values[2])) << x;
  }
}

TEST(ListingOracle, EveryDeliberateDifferenceHasItsReason) {
  for (std::size_t k = 0; k < kDeliberateDifferences.size(); ++k) {
    const DeliberateDifference& entry = kDeliberateDifferences[k];
    EXPECT_EQ(static_cast<std::size_t>(entry.id), k) << entry.name;
    EXPECT_FALSE(entry.what.empty()) << entry.name;
    EXPECT_FALSE(entry.reason.empty()) << entry.name;
  }
}

}  // namespace
}  // namespace tmbs::listing_testing
