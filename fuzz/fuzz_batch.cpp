// libFuzzer target: the batch layer as a command runs it. The first bytes choose a command
// (lengths, wrench, rates, jacobian, pose: one result row per input row; assemblies' search
// is too slow per row for a fuzzer), an output format and which of its
// options are given (an option and a column of the same group conflict); the rest is the CSV
// input, read through io::BatchInput (column mapping, pass-through columns and their renaming)
// and written by the table writers, in-process through the same CLI11 parse as main().
//
// Checked on every input (abort on a violation):
// - the exit status is 0, 1 or 2, and a message is written when it is not 0;
// - JSON output is valid UTF-8 and valid JSON (a checker of its own below): an array of
//   objects, no key repeated in an object, control bytes escaped; every row whose status is
//   "ok" has only finite numbers (no null);
// - CSV output reads back with the same number of fields in every record;
// - "(N rows written before it)" names no more rows than the output holds.
// With the failure bit set the command runs a second time on an output that refuses to grow
// past a byte limit taken from the input (a sealed memfd: write() fails with EPERM, as a full
// disk fails): when the whole output is longer than the limit the command must exit 2 saying
// "cannot write the output", and what it wrote must be a prefix of the whole output; when it
// fits, the run must be the same as the first.
// With the sixth bit set, pose runs again with --threads 1 (every row after the one before, on
// one thread), and its output, messages and status must be those of the first run (rows in
// chains on the machine's cores).
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "json_check.hpp"
#include "run_command.hpp"
#include "tmbs/io/csv_reader.hpp"

namespace {

using fuzz::check;
using fuzz::MemFile;
using fuzz::Run;
using fuzz::run_command;

/// A command, the option of its first input group and a value for it, and the option of its
/// second group (if any) with a value.
struct Command {
  const char* name;
  const char* first_option;
  const char* first_value;
  const char* second_option;
  const char* second_value;
};

constexpr Command kCommands[] = {
    {"lengths", "--pose", "0.349,0,0,0,0,0", nullptr, nullptr},
    {"wrench", "--pose", "0,0,0.1,1,0,0", "--forces", "100,200,300,400,500,600"},
    {"rates", "--pose", "0,0.1,0,0,0,0", "--rates", "0.1,0,0,0,0,1"},
    {"jacobian", "--pose", "0,0,0,0,0,0", nullptr, nullptr},
    {"pose", "--lengths", "160,161,162,160,161,162", nullptr, nullptr},
};
constexpr const char* kFormats[] = {"text", "csv", "json", "auto"};

/// The records of a CSV text (header included); aborts if they differ in length.
std::size_t csv_records(const std::string& text) {
  tmbs::io::CsvReader reader{std::string_view(text)};
  std::size_t records = 0;
  std::size_t fields = 0;
  for (;;) {
    const tmbs::io::CsvReadStatus status = reader.next();
    if (status == tmbs::io::CsvReadStatus::kEnd) {
      return records;
    }
    check(status == tmbs::io::CsvReadStatus::kRecord);
    if (records == 0) {
      fields = reader.fields().size();
    }
    check(reader.fields().size() == fields);
    ++records;
  }
}

/// N of "(N rows written before it)" or "(1 row written before it)" at the end of a message
/// line. The same words inside a message (an input's column name or field echoed in it) are
/// not the count: only an occurrence that ends its line and follows digits is.
std::optional<std::size_t> rows_claimed(const std::string& err) {
  for (const std::string_view tail : {" rows written before it)\n", " row written before it)\n"}) {
    for (std::size_t at = err.rfind(tail); at != std::string::npos;
         at = at == 0 ? std::string::npos : err.rfind(tail, at - 1)) {
      std::size_t start = at;
      while (start > 0 && err[start - 1] >= '0' && err[start - 1] <= '9') {
        --start;
      }
      if (start < at && start > 0 && err[start - 1] == '(') {
        return std::strtoull(err.c_str() + start, nullptr, 10);
      }
    }
  }
  return std::nullopt;
}

/// The properties of one run's output, in `format`.
void check_output(const Run& run, std::string_view format) {
  check(run.status == 0 || run.status == 1 || run.status == 2);
  check(run.status == 0 || !run.err.empty());
  std::optional<std::size_t> rows;
  if (format == "json" && !run.out.empty()) {
    const fuzz::JsonTable table = fuzz::check_json_table(run.out);
    check(table.valid);
    check(table.ok_rows_finite);
    check(table.unique_keys);
    rows = table.rows;
  } else if (format == "csv" && !run.out.empty()) {
    const std::size_t records = csv_records(run.out);
    rows = records == 0 ? 0 : records - 1;
  }
  if (const auto claimed = rows_claimed(run.err); claimed && rows) {
    check(*rows == *claimed);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) {
    return 0;
  }
  const Command& command = kCommands[data[0] % std::size(kCommands)];
  const std::string_view format = kFormats[data[1] & 3U];
  const bool first_option = (data[1] & 4U) != 0;
  const bool second_option = (data[1] & 8U) != 0;
  const bool inject_failure = (data[1] & 16U) != 0;
  const std::size_t limit = std::size_t{data[2]} * 8;
  // A bounded input keeps each execution short (the pose solver runs once per row).
  const std::string csv(reinterpret_cast<const char*>(data) + 3,
                        std::min<std::size_t>(size - 3, 4096));

  const MemFile input(0);
  check(::pwrite(input.fd, csv.data(), csv.size(), 0) == static_cast<ssize_t>(csv.size()));
  std::vector<std::string> args = {"tmbs",       command.name, "--input",
                                   input.path(), "--format",   std::string(format)};
  if (first_option) {
    args.insert(args.end(), {command.first_option, command.first_value});
  }
  if (command.second_option != nullptr && second_option) {
    args.insert(args.end(), {command.second_option, command.second_value});
  }
  const Run whole = run_command(args, std::nullopt);
  check_output(whole, format);
  if ((data[1] & 32U) != 0 && std::string_view(command.name) == "pose") {
    std::vector<std::string> one_thread = args;
    one_thread.insert(one_thread.end(), {"--threads", "1"});
    const Run one = run_command(one_thread, std::nullopt);
    check(one.status == whole.status && one.out == whole.out && one.err == whole.err);
  }
  if (!inject_failure) {
    return 0;
  }
  const Run cut = run_command(args, limit);
  if (whole.out.size() <= limit) {
    check(cut.status == whole.status && cut.out == whole.out && cut.err == whole.err);
    return 0;
  }
  check(cut.status == 2);
  check(cut.err.find("cannot write the output") != std::string::npos);
  check(cut.out.size() <= limit && whole.out.compare(0, cut.out.size(), cut.out) == 0);
  // A message that counts rows counts only rows that reached the output.
  check(!rows_claimed(cut.err));
  return 0;
}
