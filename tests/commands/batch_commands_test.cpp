// The batch commands' input, output and configuration as a user meets them: bad rows and
// usage errors, help examples, --config files, a full disk.

#include "batch_support.hpp"

namespace tmbs::cli::testing {
namespace {

// --- input errors ----------------------------------------------------------------------------

TEST(BadInput, BadRowsGiveStatusTwoWithTheLineAndKeepTheRowsBefore) {
  struct Case {
    const char* what;
    const char* bad_row;
    const char* message;
  };
  const Case cases[] = {
      {"not a number", "0,abc,0,0,0,0", "line 4, column EUy: \"abc\" is not a number"},
      {"too few fields", "0,0,0,0,0", "line 4: 5 fields, but the header has 6 columns"},
      {"too many fields", "0,0,0,0,0,0,0", "line 4: 7 fields, but the header has 6 columns"},
      {"empty field", "0,0,0,0,,0", "line 4, column Y: is empty"},
  };
  for (const Case& test : cases) {
    const std::string input = std::string("EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n# comment\n") +
                              test.bad_row + "\n0,0,0,0,0,0\n";
    const RunResult result = run_tmbs("lengths -f csv -i -", input);
    EXPECT_EQ(result.status, 2) << test.what;
    EXPECT_NE(result.err.find(test.message), std::string::npos) << test.what << ": " << result.err;
    EXPECT_EQ(parse_csv(result.out).rows.size(), 1u) << test.what;
  }
  // nan and inf, as tmbs writes a failed row's numbers, make a failed row: the rest still runs.
  for (const char* bad_row : {"0,0,nan,0,0,0", "0,0,0,inf,0,0"}) {
    const RunResult result =
        run_tmbs("lengths -f csv -i -",
                 std::string("EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n") + bad_row + "\n0,0,0,0,0,0\n");
    EXPECT_EQ(result.status, 1) << bad_row;
    const CsvTable table = parse_csv(result.out);
    ASSERT_EQ(table.rows.size(), 3u) << bad_row;
    EXPECT_NE(table.text(1, "status"), "ok");
    EXPECT_EQ(table.text(2, "status"), "ok");
  }
  // JSON stays a valid document when a bad row stops the run.
  const RunResult json = run_tmbs("lengths -f json -i -", "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\nx\n");
  EXPECT_EQ(json.status, 2);
  EXPECT_EQ(nlohmann::json::parse(json.out).size(), 1u);
}

TEST(BadInput, UsageErrorsGiveStatusTwoAndAMessage) {
  struct Case {
    const char* arguments;
    const char* message;
  };
  const Case cases[] = {
      {"lengths", "give --pose or --input FILE"},
      {"lengths --pose 1,2,3", "--pose: expected 6 numbers, found 3"},
      {"lengths --pose 0,0,0,0,0,x", "--pose: value 6 \"x\" is not a number"},
      {"lengths --pose 0,0,0,0,0,0 --format xml", "--format"},
      {"lengths --input /nonexistent.csv", "cannot open input \"/nonexistent.csv\""},
      {"wrench --pose 0,0,0,0,0,0", "give --forces or --input FILE"},
      {"rates --pose 0,0,0,0,0,0", "give --rates or --input FILE"},
      {"lengths --bogus", "bogus"},
  };
  for (const Case& test : cases) {
    const RunResult result = run_tmbs(test.arguments);
    EXPECT_EQ(result.status, 2) << test.arguments;
    EXPECT_NE(result.err.find(test.message), std::string::npos)
        << test.arguments << ": " << result.err;
    EXPECT_TRUE(result.out.empty()) << test.arguments;
  }
}

TEST(BadInput, HeaderProblemsAreNamed) {
  const RunResult missing = run_tmbs("pose -i -", "L1,L2,L3,L4,L5\n1,2,3,4,5\n");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("the header has no column L6"), std::string::npos) << missing.err;
  const RunResult none = run_tmbs("pose -i -", "# nothing\n");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("no header row"), std::string::npos) << none.err;
  const RunResult both = run_tmbs("wrench -i - --forces 1,1,1,1,1,1",
                                  "EUx,EUy,EUz,X,Y,Z,Q1,Q2,Q3,Q4,Q5,Q6\n0,0,0,0,0,0,1,1,1,1,1,1\n");
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("give one or the other"), std::string::npos) << both.err;
  // An option supplies a group that the file lacks: constant forces over a file of poses.
  const RunResult constant =
      run_tmbs("wrench -f csv -i - --forces 1,1,1,1,1,1", "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n");
  EXPECT_EQ(constant.status, 0) << constant.err;
  EXPECT_EQ(parse_csv(constant.out).number(0, "Q6"), 1.0);
}

TEST(Help, EverySubcommandHasAWorkedExample) {
  for (const char* command : {"lengths", "wrench", "rates", "jacobian", "pose"}) {
    const RunResult result = run_tmbs(std::string(command) + " --help");
    EXPECT_EQ(result.status, 0) << command;
    EXPECT_NE(result.out.find("Example"), std::string::npos) << command;
    EXPECT_NE(result.out.find(std::string("tmbs ") + command + " --"), std::string::npos)
        << command;
  }
}

// --- configuration files ---------------------------------------------------------------------

std::string scaled_tmbs_toml() {
  // The TMBS scaled by two: radii, HGT and DNEUTRAL doubled, CONFIG's half angles kept.
  return "[geometry]\nhgt = 251.45999999999998\ndneutral = 320.0066\n"
         "[geometry.circles]\nbase_radius = 250.0\nplatform_radius = 200.0\n"
         "base_half_angle_deg = 4.1288687\nplatform_half_angle_deg = 5.1636072\n"
         "base_start_angle_deg = 0.0\nplatform_start_angle_deg = -60.0\n"
         "[mass]\ninertia = [59000.0, 59000.0, 118000.0]\nmass_menu = 468.75\n"
         "mass_dynamics = 192.0\ngravity = 386.40000000000003\n";
}

TEST(ConfigOption, AScaledTmbsHasExactlyTwiceTheLengthsBeforeOrAfterTheSubcommand) {
  const std::string config = write_file("scaled.toml", scaled_tmbs_toml());
  const Vector6d pose = (Vector6d() << 0.1, -0.2, 0.3, 4.0, -5.0, 6.0).finished();
  const Vector6d doubled = (Vector6d() << 0.1, -0.2, 0.3, 8.0, -10.0, 12.0).finished();
  const CsvTable tmbs = parse_csv(run_tmbs("lengths -f csv --pose " + csv_of(pose)).out);
  for (const std::string& arguments :
       {"--config " + config + " lengths -f csv --pose " + csv_of(doubled),
        "lengths --config " + config + " -f csv --pose " + csv_of(doubled)}) {
    const RunResult result = run_tmbs(arguments);
    ASSERT_EQ(result.status, 0) << result.err;
    // Scaling by a power of two is exact in binary floating point.
    EXPECT_EQ(row_vector(parse_csv(result.out), 0, "L"), 2.0 * row_vector(tmbs, 0, "L"));
  }
}

TEST(ConfigOption, DataTmbsTomlGivesTheSameOutputAsTheDefault) {
  const std::string data = std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml";
  for (const char* command : {"jacobian --pose 0.349,0,0,0,0,30",
                              "pose --lengths 150,160,170,"
                              "160,150,170"}) {
    const RunResult with_file = run_tmbs(fmt::format("{} -f csv --config {}", command, data));
    const RunResult embedded = run_tmbs(fmt::format("{} -f csv", command));
    EXPECT_EQ(with_file.status, 0) << with_file.err;
    EXPECT_EQ(with_file.out, embedded.out);
  }
}

TEST(ConfigOption, InvalidConfigurationsGiveStatusTwoAndNameTheKey) {
  std::string unknown = scaled_tmbs_toml();
  unknown.insert(unknown.find("gravity"), "gravty = 1.0\n");
  std::string bad_type = scaled_tmbs_toml();
  bad_type.replace(bad_type.find("320.0066"), 8, "[1, 2]");
  const std::pair<std::string, std::string> cases[] = {
      {unknown, "key 'mass.gravty': unknown key"},
      {bad_type, "key 'geometry.dneutral': expected a number, found an array"},
      {"geometry = 1\n", "key 'geometry': expected a table"},
  };
  for (const auto& [text, message] : cases) {
    const std::string path = write_file("invalid.toml", text);
    for (const std::string& arguments :
         {"--config " + path + " lengths --pose 0,0,0,0,0,0", "menu --config " + path}) {
      const RunResult result = run_tmbs(arguments);
      EXPECT_EQ(result.status, 2) << arguments;
      EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
      EXPECT_NE(result.err.find(path), std::string::npos) << result.err;
    }
  }
  const RunResult missing = run_tmbs("--config /nonexistent.toml lengths --pose 0,0,0,0,0,0");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("cannot read configuration file \"/nonexistent.toml\""),
            std::string::npos);
}

TEST(ConfigOption, PosesOutsideTheStrokeLimitsAreFlaggedPerRow) {
  std::string text = read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
  // The stroke table belongs to [geometry]: insert it before [mass].
  text.insert(text.find("[mass]"), "[geometry.stroke]\nmin_length = 140.0\nmax_length = 182.0\n");
  const std::string config = write_file("stroke.toml", text);
  std::vector<Vector6d> poses;
  for (const Table52Row& row : table_5_2()) {
    poses.push_back(row.pose);
  }
  const RunResult result = run_tmbs("lengths -f csv --config " + config + " --input " +
                                    write_file("stroke-poses.csv", pose_file(poses)));
  // A limit given to a computing command: a row outside it is not ok, exit status 1.
  EXPECT_EQ(result.status, 1) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.text(0, "within_stroke"), "true");   // 160.0 x 6
  EXPECT_EQ(table.text(1, "within_stroke"), "false");  // 136.6 < 140 and 186.1 > 182
  EXPECT_EQ(table.text(2, "within_stroke"), "false");  // 184.5 > 182
  EXPECT_EQ(table.text(0, "status"), "ok");
  EXPECT_NE(table.text(1, "status").find("L1 = 136.602 < min_length 140 in"), std::string::npos)
      << table.text(1, "status");
  // Every command that takes a pose flags it; pose flags the given lengths.
  for (const char* command :
       {"wrench --forces 1,1,1,1,1,1 --pose 0.349,0,0,0,0,0",
        "rates --rates 0,0,0,0,0,1 --pose 0.349,0,0,0,0,0", "jacobian --pose 0.349,0,0,0,0,0",
        "pose --lengths 136.6,137.9,157.9,162.7,186.1,180.9"}) {
    const RunResult flagged = run_tmbs(fmt::format("{} -f csv --config {}", command, config));
    EXPECT_EQ(flagged.status, 1) << command << ": " << flagged.err;
    EXPECT_EQ(parse_csv(flagged.out).text(0, "within_stroke"), "false") << command;
    EXPECT_NE(parse_csv(flagged.out).text(0, "status").find("outside the stroke"),
              std::string::npos)
        << command;
  }
}

TEST(BadOutput, AFullDiskIsAnErrorNotSilentLoss) {
  const std::string command = std::string("'") + TMBS_EXECUTABLE +
                              "' lengths --pose 0,0,0,0,0,0 -f csv > /dev/full 2> '" +
                              scratch_dir() + "/full.txt'";
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  EXPECT_NE(read_file(scratch_dir() + "/full.txt").find("cannot write the output"),
            std::string::npos);
}

TEST(BadOutput, AnInputErrorAfterAFailedWriteReportsTheWriteAndCountsNoRows) {
  // Two good rows, then a bad number: the rows before it never reach /dev/full, so the
  // message must be the failed write, not "(2 rows written before it)".
  const std::string input =
      write_file("bad_after_two.csv", "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n0,0,0,1,0,0\n0,0,x,0,0,0\n");
  const std::string command = std::string("'") + TMBS_EXECUTABLE + "' lengths --input '" + input +
                              "' -f json > /dev/full 2> '" + scratch_dir() + "/full_input.txt'";
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  const std::string message = read_file(scratch_dir() + "/full_input.txt");
  EXPECT_NE(message.find("cannot write the output"), std::string::npos) << message;
  EXPECT_EQ(message.find("written before it"), std::string::npos) << message;
}

}  // namespace
}  // namespace tmbs::cli::testing
