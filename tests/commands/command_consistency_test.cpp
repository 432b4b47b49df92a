// The commands agree with each other through the executable: chained commands' column names,
// --columns everywhere, pass-through columns, text and JSON output, the plots' edges and
// labels, the menu's number syntax in option values, hold below the base, the D matrix's mass.

#include "shell_support.hpp"

namespace {

using namespace shell;

// ---------------------------------------------------------------------------------------------
// Inconsistencies

// No header repeats a name after chaining, and the stroke flag is within_stroke.
TEST(CommandConsistency, ChainedCommandsDoNotRepeatColumnNames) {
  const std::string path = write_file("chain.csv", "EUx,EUy,EUz,X,Y,Z\n0,0,0,1,0,0\n");
  const std::string config = write_file(
      "stroke.toml", config_with("# [geometry.stroke]\n# min_length = 130.0            # [in]\n"
                                 "# max_length = 190.0            # [in]",
                                 "[geometry.stroke]\nmin_length = 130.0\nmax_length = 190.0"));
  const RunResult run = run_shell(
      "tmbs lengths -f csv --config '" + config + "' --input '" + path +
      "' | tmbs pose -f csv --input - | tmbs lengths -f csv --config '" + config + "' --input -");
  ASSERT_EQ(run.status, 0) << run.err;
  const Table table = parse_table(run.out);
  std::vector<std::string> names;
  for (const std::string& title : table.header) {
    const std::string name = title.substr(0, title.find(" ["));
    for (const std::string& seen : names) {
      EXPECT_NE(seen, name) << run.out;
    }
    names.push_back(name);
  }
  EXPECT_GE(column(table, "within_stroke"), 0) << run.out;
  EXPECT_LT(column(table, "in_stroke"), 0) << run.out;
}

/// The names of a CSV header, without their units.
std::vector<std::string> header_names(const std::string& csv) {
  std::vector<std::string> names;
  for (const std::string& title : parse_table(csv).header) {
    names.push_back(title.substr(0, title.find(" [")));
  }
  return names;
}

/// A motion for trajectory: simulate's rows.
std::string motion_file() {
  const RunResult motion = run_tmbs("simulate -f csv --end-time 0.1");
  EXPECT_EQ(motion.status, 0) << motion.err;
  return write_file("columns_motion.csv", motion.out);
}

// --columns on every command that writes a table: the columns named, in their order, in CSV
// and JSON; an unknown name is a usage error that names it and lists the columns.
TEST(CommandConsistency, ColumnsOptionOnEveryCommand) {
  const std::string motion = motion_file();
  struct Case {
    std::string command;
    std::vector<std::string> columns;
  };
  const std::vector<Case> cases = {
      {"lengths --pose 0,0,0,0,0,0", {"L2", "L1"}},
      {"pose --lengths 160,160,160,160,160,160", {"Z", "status", "EUx"}},
      {"wrench --pose 0,0,0,0,0,0 --forces 1,1,1,1,1,1", {"FZ", "status"}},
      {"rates --pose 0,0,0,0,0,0 --rates 0,0,0,0,0,1", {"LD6", "WZ"}},
      {"jacobian --pose 0,0,0,0,0,0", {"cond_S", "D11"}},
      {"assemblies --lengths 160,160,160,160,160,160", {"mode", "Z", "status"}},
      {"hold", {"L1", "Q1"}},
      {"simulate --end-time 0.1", {"Z", "T"}},
      {"servo --step Z,1 --end-time 0.01", {"ERR3", "T"}},
      {"servo --sweep Z --points 3", {"gain", "frequency"}},
      {"trajectory --input '" + motion + "'", {"Q1", "T", "in_L1"}},
      {"trajectory --summary --input '" + motion + "'", {"max", "quantity"}},
      {"workspace --stroke 130,190", {"max", "dof"}},
      {"workspace --stroke 130,190 --slices --rays 16 --grid 4 --cells 4", {"size", "plane"}},
  };
  for (const Case& c : cases) {
    std::string list;
    for (const std::string& name : c.columns) {
      list += (list.empty() ? "" : ",") + name;
    }
    const RunResult run = run_tmbs(c.command + " -f csv --columns " + list);
    ASSERT_EQ(run.status, 0) << c.command << ": " << run.err;
    EXPECT_EQ(header_names(run.out), c.columns) << c.command << ":\n" << run.out;
    const RunResult json = run_tmbs(c.command + " -f json --columns " + list);
    ASSERT_EQ(json.status, 0) << c.command << ": " << json.err;
    const nlohmann::ordered_json rows = nlohmann::ordered_json::parse(json.out);
    ASSERT_FALSE(rows.empty()) << c.command;
    std::vector<std::string> keys;
    for (const auto& item : rows[0].items()) {
      keys.push_back(item.key());
    }
    EXPECT_EQ(keys, c.columns) << c.command << ":\n" << json.out;
    // Text: the header names them in the same order (and nothing else).
    const RunResult text = run_tmbs(c.command + " -f text --columns " + list);
    ASSERT_EQ(text.status, 0) << c.command << ": " << text.err;
    std::vector<std::string> words;
    std::istringstream header(text.out.substr(0, text.out.find('\n')));
    for (std::string word; header >> word;) {
      if (word.front() != '[') {
        words.push_back(word);
      }
    }
    EXPECT_EQ(words, c.columns) << c.command << ":\n" << text.out;
    // --columns all: every column (as without it, off a terminal).
    EXPECT_EQ(run_tmbs(c.command + " -f csv --columns all").out,
              run_tmbs(c.command + " -f csv").out)
        << c.command;
    const RunResult bad = run_tmbs(c.command + " -f csv --columns " + list + ",L9x");
    EXPECT_EQ(bad.status, 2) << c.command;
    EXPECT_TRUE(contains(bad.err, "no column \"L9x\"")) << c.command << ": " << bad.err;
    EXPECT_TRUE(contains(bad.err, "the columns are ")) << bad.err;
    EXPECT_TRUE(bad.out.empty()) << c.command << ": " << bad.out;
    const RunResult twice = run_tmbs(c.command + " -f csv --columns " + list + "," + c.columns[0]);
    EXPECT_EQ(twice.status, 2) << c.command;
    EXPECT_TRUE(contains(twice.err, c.columns[0] + " is named twice")) << twice.err;
    const RunResult empty = run_tmbs(c.command + " -f csv --columns ''");
    EXPECT_EQ(empty.status, 2) << c.command;
    EXPECT_TRUE(contains(empty.err, "--columns")) << empty.err;
  }
  const RunResult near = run_tmbs("lengths --pose 0,0,0,0,0,0 --columns l1");
  EXPECT_EQ(near.status, 2);
  EXPECT_TRUE(contains(near.err, "did you mean \"L1\"?")) << near.err;
}

// Pass-through columns are named by their output names, and a row's status decides the exit
// status whether or not the status column is shown.
TEST(CommandConsistency, ColumnsNamePassThroughAndKeepTheStatus) {
  const std::string path =
      write_file("columns_pass.csv",
                 "label,EUx,EUy,EUz,X,Y,Z,L1\nfirst,0,0,0,0,0,0,1\nsecond,0,0,0,1e155,0,0,2\n");
  const RunResult run = run_tmbs("lengths -f csv --columns in_L1,label,L1 --input '" + path + "'");
  EXPECT_EQ(run.status, 1) << run.err;  // the second row overflows
  EXPECT_EQ(header_names(run.out), (std::vector<std::string>{"in_L1", "label", "L1"})) << run.out;
  const Table table = parse_table(run.out);
  ASSERT_EQ(table.rows.size(), 2U) << run.out;
  EXPECT_EQ(table.rows[0][0], "1");
  EXPECT_EQ(table.rows[1][1], "second");
  EXPECT_TRUE(contains(run.err, "1 of 2 rows failed")) << run.err;
  const RunResult ok = run_tmbs("lengths -f csv --columns L1 --pose 0,0,0,0,0,0");
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// Text output stays aligned with pass-through fields wider than the default column width:
// every line of the table is as long as the header.
TEST(CommandConsistency, TextStaysAlignedWithLongPassThroughFields) {
  const std::string path = write_file(
      "columns_long.csv",
      "EUx,EUy,EUz,X,Y,Z,label\n0,0,0,0,0,0,short\n0,0,0,1,0,0,a label much wider than twelve\n"
      "0,0,0,2,0,0,\xc3\xa9t\xc3\xa9\n");
  const RunResult run = run_tmbs("lengths -f text --input '" + path + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> lines = split(run.out, '\n');
  ASSERT_GE(lines.size(), 4U) << run.out;
  const auto characters = [](const std::string& line) {
    std::size_t count = 0;
    for (const char c : line) {
      count += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
    }
    return count;
  };
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_EQ(characters(lines[k]), characters(lines[0])) << run.out;
  }
  // The label column ends where its header ends.
  const std::size_t end = lines[0].find("label") + 5;
  EXPECT_EQ(lines[2].find("twelve") + 6, end) << run.out;
}

// JSON output is valid UTF-8 whatever bytes a pass-through column held.
TEST(CommandConsistency, JsonEscapesNonUtf8PassThrough) {
  const std::string path =
      write_file("latin1.csv", "EUx,EUy,EUz,X,Y,Z,label\n0,0,0,0,0,0,caf\xE9\n");
  const RunResult run = run_tmbs("lengths -f json --input '" + path + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(nlohmann::json::accept(run.out)) << run.out;
}

// The plot: a run too short to draw is refused up front (status 2), and a temporary folder
// that cannot be used loses the plot, said on stderr (status 1), but not the table.
TEST(CommandConsistency, PlotEdges) {
  const std::string png = scratch() + "/plot.png";
  for (const std::string command : {"simulate", "servo --step Z,0.1"}) {
    const RunResult empty = run_tmbs(command + " -f csv --end-time 0 --plot '" + png + "'");
    EXPECT_EQ(empty.status, 2) << command << ": " << empty.err;
    EXPECT_TRUE(contains(empty.err, "--plot needs a run longer than 0 s")) << empty.err;
    EXPECT_TRUE(empty.out.empty()) << empty.out;
    const RunResult bad_tmp = run_shell("TMPDIR=/nonexistent/dir tmbs " + command +
                                        " -f csv --end-time 0.1 --plot '" + png + "'");
    EXPECT_EQ(bad_tmp.status, 1) << command << ": " << bad_tmp.err;
    EXPECT_GE(parse_table(bad_tmp.out).rows.size(), 2U) << bad_tmp.err;
    EXPECT_TRUE(contains(bad_tmp.err, "no plot written to")) << bad_tmp.err;
    EXPECT_TRUE(contains(bad_tmp.err, "/nonexistent/dir")) << bad_tmp.err;
    EXPECT_TRUE(contains(bad_tmp.err, "the table was written")) << bad_tmp.err;
  }
}

// --plot '' names no file: refused as every empty option value is.
TEST(CommandConsistency, PlotWithAnEmptyName) {
  for (const std::string& command :
       {std::string("simulate -f csv --end-time 0.1"),
        std::string("servo --step Z,0.1 --end-time 0.1"),
        "trajectory --input '" +
            write_file("still-plot.csv",
                       "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0\n0.02,0,0,0,0,0,0\n") +
            "'"}) {
    const RunResult no_name = run_tmbs(command + " --plot ''");
    EXPECT_EQ(no_name.status, 2) << command << "\n" << no_name.err;
    EXPECT_TRUE(contains(no_name.err, "--plot: an empty value is not allowed")) << no_name.err;
    EXPECT_TRUE(no_name.out.empty()) << command;
  }
}

std::string joined(const std::vector<std::string>& fields) {
  std::string text;
  for (const std::string& field : fields) {
    if (!text.empty()) {
      text.push_back(',');
    }
    text.append(field);
  }
  return text;
}

// A panel whose values differ only in their last digits (the platform held at rest, where
// the lengths drift by round-off) is drawn as deviations from the middle of its range, so
// that its tick labels differ; other panels keep gnuplot's %g. The script is read from a
// stand-in gnuplot on PATH that keeps it and writes the smallest picture that ends as a PNG does.
// A stand-in gnuplot in a folder of its own that keeps its script at `kept` and writes to the
// picture's temporary name (tmbs_output) a PNG signature and IEND chunk; the folder, to put
// first on PATH.
std::string fake_gnuplot(const std::string& kept) {
  const std::string folder = scratch() + "/fake-gnuplot";
  EXPECT_EQ(std::system(("mkdir -p '" + folder + "'").c_str()), 0);
  write_file("fake-gnuplot/gnuplot",
             "#!/bin/sh\ncp \"$1\" '" + kept +
                 "'\n"
                 "out=$(sed -n \"s/^tmbs_output = '\\(.*\\)'$/\\1/p\" \"$1\" | head -1)\n"
                 "printf '\\211PNG\\r\\n\\032\\nxxxx\\000\\000\\000\\000IEND\\256B\\140\\202' > "
                 "\"$out\"\n");
  EXPECT_EQ(std::system(("chmod +x '" + folder + "/gnuplot'").c_str()), 0);
  return folder;
}

TEST(CommandConsistency, PlotLabelsFollowThePanelsRange) {
  const std::string kept = scratch() + "/kept-script.gp";
  const std::string folder = fake_gnuplot(kept);
  const RunResult hold = run_tmbs("hold -f csv");
  const Table forces = parse_table(hold.out);
  ASSERT_EQ(forces.rows.size(), 1U) << hold.out;
  std::vector<std::string> held;
  for (int i = 1; i <= 6; ++i) {
    std::string name = "Q";
    name += std::to_string(i);  // (not "Q" + ...: GCC 12's false -Wrestrict)
    const int index = column(forces, name);
    ASSERT_GE(index, 0) << hold.out;
    held.push_back(forces.rows[0][static_cast<std::size_t>(index)]);
  }
  const std::string png = scratch() + "/held.png";
  const RunResult run = run_shell("PATH='" + folder + "':\"$PATH\" tmbs simulate -f csv --forces " +
                                  joined(held) + " --end-time 0.5 --plot '" + png + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string script = read_file(kept);
  EXPECT_TRUE(contains(script, "set ylabel 'length L_i - 160.0032866675")) << script;
  EXPECT_TRUE(contains(script, "(column(1+i) - 160.0032866675")) << script;
  EXPECT_TRUE(contains(script, "set format y '%.6g'")) << script;
}

// trajectory's plot follows the same rule: a motion whose lengths differ only in their last
// digits (heave steps of 1e-11 in, far below the round-off of 160 in shown to 6 digits) has
// its lengths drawn as deviations from mid-range, the limits drawn on the same scale; a panel
// with limits spans them, and keeps %g.
TEST(CommandConsistency, TrajectoryPlotLabelsFollowThePanelsRange) {
  const std::string kept = scratch() + "/kept-trajectory.gp";
  const std::string folder = fake_gnuplot(kept);
  std::string motion = "T,EUx,EUy,EUz,X,Y,Z\n";
  for (int k = 0; k <= 20; ++k) {
    motion += std::to_string(0.01 * k) + ",0,0,0,0,0," + std::to_string(k) + "e-11\n";
  }
  const std::string input = write_file("tiny-heave.csv", motion);
  const std::string png = scratch() + "/tiny-heave.png";
  const RunResult run =
      run_shell("PATH='" + folder + "':\"$PATH\" tmbs trajectory -f csv --input '" + input +
                "' --plot '" + png + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string script = read_file(kept);
  EXPECT_TRUE(contains(script, "set ylabel 'length L_i - 160.0032866675")) << script;
  EXPECT_TRUE(contains(script, "(column(1+i) - 160.0032866675")) << script;
  // With stroke limits the lengths panel spans them: plain labels, limits at their values.
  const RunResult limited = run_shell(
      "PATH='" + folder + "':\"$PATH\" tmbs trajectory -f csv --stroke 130,190 --input '" + input +
      "' --plot '" + png + "'");
  ASSERT_EQ(limited.status, 0) << limited.err;
  const std::string plain = read_file(kept);
  EXPECT_TRUE(contains(plain, "set ylabel 'length L_i [in]'")) << plain;
  EXPECT_TRUE(contains(plain, ", 130 with lines lt 7 notitle")) << plain;
  EXPECT_TRUE(contains(plain, "set label 1 'min 130 in' at graph 0.01, first 130")) << plain;
  EXPECT_FALSE(contains(plain, "(column(1+i) - 160.")) << plain;
}

// Option values accept the menu's number syntax: r*c repeats and D exponents.
TEST(CommandConsistency, OptionValuesTakeTheMenusNumberSyntax) {
  const RunResult repeated = run_tmbs("wrench -f csv --pose 0,0,0,0,0,0 --forces '6*1000'");
  const RunResult plain =
      run_tmbs("wrench -f csv --pose 0,0,0,0,0,0 --forces 1000,1000,1000,1000,1000,1000");
  EXPECT_EQ(repeated.status, 0) << repeated.err;
  EXPECT_EQ(repeated.out, plain.out);
  const RunResult d_exponent = run_tmbs("lengths -f csv --pose 0,0,0,1.5D0,0,0");
  const RunResult e_exponent = run_tmbs("lengths -f csv --pose 0,0,0,1.5E0,0,0");
  EXPECT_EQ(d_exponent.status, 0) << d_exponent.err;
  EXPECT_EQ(d_exponent.out, e_exponent.out);
}

// hold at a pose below the base is a failed row (status 1), as lengths makes it.
TEST(CommandConsistency, HoldBelowTheBaseIsAFailedRow) {
  const RunResult run = run_tmbs("hold -f csv --pose 0,0,0,0,0,-200");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_EQ(run_tmbs("lengths -f csv --pose 0,0,0,0,0,-200").status != 2, true);
}

// simulate --d-matrix and jacobian use mass_dynamics (the menu mass_menu), and the README says
// so: D at t = 0 of a run from neutral is jacobian's D at neutral whatever mass_menu is, and
// changing mass_dynamics changes both.
TEST(CommandConsistency, DecouplingMatrixMassIsTheDynamicsMass) {
  const auto d_columns = [](const std::string& csv) {
    const Table table = parse_table(csv);
    std::vector<double> d;
    for (int i = 1; i <= 6; ++i) {
      for (int j = 1; j <= 6; ++j) {
        std::string name = "D";
        name += std::to_string(10 * i + j);  // (not "D" + ...: GCC 12's false -Wrestrict)
        const int at = column(table, name);
        EXPECT_GE(at, 0) << csv;
        d.push_back(at < 0 || table.rows.empty()
                        ? 0.0
                        : std::stod(table.rows[0][static_cast<std::size_t>(at)]));
      }
    }
    return d;
  };
  const auto largest_difference = [](const std::vector<double>& a, const std::vector<double>& b) {
    double most = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      most = std::max(most, std::abs(a[k] - b[k]) / std::max(1.0, std::abs(b[k])));
    }
    return most;
  };
  const std::string menu_mass =
      write_file("menu-mass.toml", config_with("mass_menu = 468.75", "mass_menu = 192.0"));
  const std::string dynamics_mass = write_file(
      "dynamics-mass.toml", config_with("mass_dynamics = 192.0", "mass_dynamics = 468.75"));
  const std::vector<double> default_d =
      d_columns(run_tmbs("jacobian -f csv --pose 0,0,0,0,0,0").out);
  for (const std::string& config :
       {std::string(), " --config '" + menu_mass + "'", " --config '" + dynamics_mass + "'"}) {
    const RunResult simulate = run_tmbs("simulate -f csv --end-time 0 --d-matrix" + config);
    const RunResult jacobian = run_tmbs("jacobian -f csv --pose 0,0,0,0,0,0" + config);
    ASSERT_EQ(simulate.status, 0) << simulate.err;
    ASSERT_EQ(jacobian.status, 0) << jacobian.err;
    // The same formula on the same S: round-off of a few products of S^-1 (1e-9 relative).
    const double difference = largest_difference(d_columns(simulate.out), d_columns(jacobian.out));
    EXPECT_LT(difference, 1e-9) << config;
    // Only mass_dynamics moves D (the masses differ by a factor 2.4).
    EXPECT_EQ(largest_difference(d_columns(jacobian.out), default_d) > 0.1,
              config.find("dynamics-mass") != std::string::npos)
        << config;
  }
  const std::string readme = read_file(std::string(TMBS_SOURCE_DIR) + "/docs/dynamics.md");
  EXPECT_TRUE(contains(readme,
                       "`--d-matrix`: `ok` or `singular`, and D = S^-T diag(I, m, m, m) "
                       "S^-1 with m = mass_dynamics"))
      << "docs/dynamics.md's simulate columns say which mass D uses";
}

}  // namespace
