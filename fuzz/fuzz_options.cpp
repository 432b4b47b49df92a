// libFuzzer target: option values of `pose` and `simulate`. The first byte chooses the command
// (bit 0) and an output failure (bit 1, at a limit of 64 times its upper six bits); each
// following line is one option, its first byte choosing which and the rest its value (number
// syntax, tolerances, iteration counts, end time and interval, integrator settings). Every
// list is parsed as main() parses it and run: `pose` when its iteration counts are bounded (up
// to 1000, as strtod reads them), `simulate` always, its work bounded by the command's own
// rules with run_command.hpp's smaller bounds (the step estimate and the table size refuse a
// run up front, the step cap stops one), so that long runs, fine intervals and the refusals
// are all reached within a bounded time per input. Checked (abort on a violation): the status
// is 0, 1 or 2 with a message when not 0; JSON output is valid and its "ok" rows finite;
// simulate's CSV reports the instants 0, CINT, 2 CINT, ... and, when the run ends normally,
// the end time last (the report-instant rule); with the failure bit, a second run on an output
// that refuses to grow past the limit (as in fuzz_batch) exits 2 saying "cannot write the
// output" with a prefix of the whole output when that is longer, else runs as the first; no
// crash, no sanitizer report, no hang (libFuzzer's -timeout).
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "json_check.hpp"
#include "run_command.hpp"
#include "tmbs/io/csv_reader.hpp"

namespace {

using fuzz::check;

struct OptionChoice {
  const char* name;
  bool flag;  // takes no value
};

constexpr OptionChoice kPoseOptions[] = {
    {"--lengths", false},    {"--tolerance", false},     {"--max-iterations", false},
    {"--iterations", false}, {"--initial-guess", false}, {"--cold", true},
    {"--solver", false},     {"--format", false},
};
constexpr OptionChoice kSimulateOptions[] = {
    {"--end-time", false},     {"--interval", false}, {"--integrator", false}, {"--rtol", false},
    {"--atol", false},         {"--step", false},     {"--forces", false},     {"--pose", false},
    {"--rates", false},        {"--max-euy", false},  {"--stroke", false},     {"--format", false},
    {"--no-gyroscopic", true}, {"--d-matrix", true},
};

/// The value as strtod reads the whole of it; nullopt if it does not.
std::optional<double> number(const std::map<std::string, std::string>& given,
                             const std::string& name) {
  const auto found = given.find(name);
  if (found == given.end()) {
    return std::nullopt;
  }
  const char* begin = found->second.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin || *end != '\0') {
    return std::nullopt;
  }
  return value;
}

/// Whether the pose solve of these options is bounded. Values strtod cannot read are left to
/// the command only when the default applies (the option was not given).
bool pose_is_small(const std::map<std::string, std::string>& given) {
  for (const char* name : {"--max-iterations", "--iterations"}) {
    if (given.count(name) > 0) {
      const auto value = number(given, name);
      if (!value || !(*value <= 1000.0)) {
        return false;
      }
    }
  }
  return true;
}

/// The end time and report interval as simulate reads them, when strtod reads both (or they
/// are the defaults): the report-instant rule is checked against them.
bool simulate_times(const std::map<std::string, std::string>& given, double& end_time,
                    double& interval) {
  const auto read = [&](const char* name, double fallback, double& out) {
    if (given.count(name) == 0) {
      out = fallback;
      return true;
    }
    const auto value = number(given, name);
    out = value.value_or(0.0);
    return value.has_value();
  };
  const bool end_read = read("--end-time", 5.0, end_time);
  const bool interval_read = read("--interval", 0.05, interval);
  return end_read && interval_read;
}

/// The report-instant rule on simulate's CSV output: T starts at 0, rises by at most CINT
/// (each instant a multiple of it, but the last), and ends at the end time when the run ended
/// normally (status 0).
void check_instants(const std::string& csv, int status, double end_time, double interval) {
  tmbs::io::CsvReader reader{std::string_view(csv)};
  check(reader.next() == tmbs::io::CsvReadStatus::kRecord);
  const tmbs::io::CsvHeader header(reader.fields());
  const auto t_column = header.find("T");
  check(t_column.has_value());
  std::vector<double> times;
  while (reader.next() == tmbs::io::CsvReadStatus::kRecord) {
    double t = 0.0;
    check(tmbs::io::parse_number(reader.fields()[*t_column], t) == tmbs::io::NumberParse::kOk);
    times.push_back(t);
  }
  if (times.empty()) {
    return;
  }
  check(times.front() == 0.0);
  // Instants are k CINT to rounding (k / N for CINT = 1/N): 1e-9 of CINT, the rule's own
  // tolerance for an end time on the grid, is far above a double's rounding of k CINT.
  for (std::size_t k = 1; k < times.size(); ++k) {
    check(times[k] > times[k - 1]);
    check(times[k] - times[k - 1] <= interval * (1.0 + 1e-9));
    if (k + 1 < times.size()) {
      const double ratio = times[k] / interval;
      check(std::abs(ratio - std::round(ratio)) <= 1e-9 * std::max(1.0, ratio));
    }
  }
  check(times.back() <= end_time);
  if (status == 0) {
    check(times.back() == end_time);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 512) {
    return 0;
  }
  const bool simulate = (data[0] & 1U) != 0;
  const std::span<const OptionChoice> choices =
      simulate ? std::span<const OptionChoice>(kSimulateOptions)
               : std::span<const OptionChoice>(kPoseOptions);
  std::vector<std::string> args = {"tmbs", simulate ? "simulate" : "pose"};
  std::map<std::string, std::string> given;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::size_t at = 0;
  while (at < text.size() && args.size() < 24) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) {
      end = text.size();
    }
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    if (line.empty()) {
      continue;
    }
    const OptionChoice& choice = choices[static_cast<unsigned char>(line[0]) % choices.size()];
    const std::string value(line.substr(1));
    if (choice.flag) {
      args.emplace_back(choice.name);
    } else {
      args.push_back(std::string(choice.name) + "=" + value);  // "=": a value may start with -
    }
    given.emplace(choice.name, value);
  }
  if (!simulate && given.count("--lengths") == 0) {
    args.emplace_back("--lengths=160,161,162,160,161,162");
  }
  const auto format = given.find("--format");
  const std::string_view chosen = format == given.end() ? "auto" : std::string_view(format->second);
  double end_time = 0.0;
  double interval = 0.0;
  const bool times_known = simulate && simulate_times(given, end_time, interval);
  const fuzz::Run run = fuzz::run_command(args, std::nullopt, simulate || pose_is_small(given));
  if (run.status == fuzz::kParsedOnly) {
    return 0;
  }
  check(run.status == 0 || run.status == 1 || run.status == 2);
  check(run.status == 0 || !run.err.empty());
  if (chosen == "json" && !run.out.empty()) {
    const fuzz::JsonTable table = fuzz::check_json_table(run.out);
    check(table.valid && table.ok_rows_finite && table.unique_keys);
  }
  const bool csv = chosen == "csv" || (chosen == "auto" && ::isatty(STDOUT_FILENO) != 1);
  if (times_known && run.status != 2 && csv && !run.out.empty()) {
    check_instants(run.out, run.status, end_time, interval);
  }
  if ((data[0] & 2U) == 0) {
    return 0;
  }
  const std::size_t limit = static_cast<std::size_t>(data[0] >> 2U) * 64;
  const fuzz::Run cut = fuzz::run_command(args, limit, true);
  if (run.out.size() <= limit) {
    check(cut.status == run.status && cut.out == run.out && cut.err == run.err);
    return 0;
  }
  check(cut.status == 2);
  check(cut.err.find("cannot write the output") != std::string::npos);
  check(cut.out.size() <= limit && run.out.compare(0, cut.out.size(), cut.out) == 0);
  return 0;
}
