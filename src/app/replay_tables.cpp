// tmbs replay's tables: the iterations, the motion files (drive, response) and the response
// model's file.

#include <array>
#include <cerrno>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/replay.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/units.hpp"

namespace tmbs::app {
namespace {

constexpr std::array<const char*, 6> kUnits = {"rad", "rad", "rad", "in", "in", "in"};

/// What the iteration's drive is.
std::string_view drive_name(int index) {
  return index == 0 ? "target" : index == 1 ? "inverse" : "corrected";
}

using FilePointer = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

/// `path` opened for writing, or what failed.
Result<FilePointer> open_for_writing(const std::string& path) {
  FilePointer file(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!file) {
    return Error{fmt::format("cannot write \"{}\": {}", path, std::strerror(errno))};
  }
  return file;
}

/// Closes `file` after a table was written to it, or what failed.
Result<void> close_written(FilePointer file, const std::string& path) {
  Result<void> written = io::finish_output(file.get());
  io::forget_write_failure(file.get());
  const bool closed = std::fclose(file.release()) == 0;
  if (!written) {
    return Error{fmt::format("\"{}\": {}", path, written.message())};
  }
  if (!closed) {
    return Error{fmt::format("cannot write \"{}\": {}", path, std::strerror(errno))};
  }
  return success();
}

/// The response model's column title of element (i, j): "Z/EUx re", "Z/EUx im", "Z/EUx coh".
std::string element_title(int i, int j, std::string_view part) {
  return fmt::format("{}/{} {}", sim::kDofNames[static_cast<std::size_t>(i)],
                     sim::kDofNames[static_cast<std::size_t>(j)], part);
}

constexpr std::string_view kModelFirstLine = "# tmbs replay response model";
constexpr std::string_view kKeyPrefix = "# loop: ";

}  // namespace

std::vector<io::Column> replay_columns() {
  std::vector<io::Column> columns = {{"iteration", "", 0}, {"drive", ""}};
  for (const std::string_view kind : {"RMS_", "PEAK_"}) {
    for (int j = 0; j < 6; ++j) {
      columns.push_back({fmt::format("{}{}", kind, sim::kDofNames[static_cast<std::size_t>(j)]),
                         kUnits[static_cast<std::size_t>(j)], 3, true});
    }
  }
  for (int j = 0; j < 6; ++j) {
    columns.push_back(
        {fmt::format("SHARE_{}", sim::kDofNames[static_cast<std::size_t>(j)]), "", 3, true});
  }
  columns.push_back({"worst", "", 3, true});
  columns.push_back({"kept", ""});
  columns.push_back({"status", ""});
  return columns;
}

void replay_cells(const sim::ReplayIteration& iteration, bool kept, double tolerance,
                  std::vector<io::Cell>& cells) {
  cells.clear();
  cells.emplace_back(static_cast<long long>(iteration.index));
  cells.emplace_back(drive_name(iteration.index));
  const bool complete = iteration.status == Status::kOk;
  for (const Vector6d* values : {&iteration.rms_error, &iteration.peak_error, &iteration.share}) {
    for (int j = 0; j < 6; ++j) {
      cells.emplace_back(complete ? io::Cell((*values)(j)) : io::Cell(io::kNoValue));
    }
  }
  cells.emplace_back(complete ? io::Cell(iteration.worst_share) : io::Cell(io::kNoValue));
  cells.emplace_back(kept);
  cells.emplace_back(!complete                            ? describe(iteration.status)
                     : iteration.worst_share <= tolerance ? std::string_view("within tolerance")
                                                          : std::string_view("above tolerance"));
}

std::vector<io::Column> motion_columns() {
  std::vector<io::Column> columns = {{"T", "s", 6}};
  for (int j = 0; j < 6; ++j) {
    columns.push_back(
        {sim::kDofNames[static_cast<std::size_t>(j)], kUnits[static_cast<std::size_t>(j)], 6});
  }
  return columns;
}

Result<void> write_motion_file(const std::string& path, const std::vector<double>& time_s,
                               const std::vector<Vector6d>& poses, bool degrees) {
  Result<FilePointer> file = open_for_writing(path);
  if (!file) {
    return file.error();
  }
  std::vector<io::Column> columns = motion_columns();
  if (degrees) {
    io::show_in_degrees(columns);
  }
  {
    io::TableWriter writer(file->get(), io::OutputFormat::kCsv, columns);
    std::array<io::Cell, 7> cells;
    for (std::size_t k = 0; k < poses.size() && k < time_s.size(); ++k) {
      cells[0] = time_s[k];
      for (int j = 0; j < 6; ++j) {
        cells[static_cast<std::size_t>(j) + 1] = poses[k](j);
      }
      writer.write_row(cells.data());
    }
    writer.finish();
    if (writer.failed()) {
      io::note_write_failure(file->get(), writer.error_number());
    }
  }
  return close_written(std::move(*file), path);
}

std::string response_model_key(const Platform& platform, const ReplayPlan& plan) {
  // The settings a response depends on, and an FNV-1a hash of the platform's numbers.
  std::uint64_t hash = 14695981039346656037ULL;
  const auto mix = [&hash](double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    for (int b = 0; b < 8; ++b) {
      hash ^= (bits >> (8 * b)) & 0xFFU;
      hash *= 1099511628211ULL;
    }
  };
  const Geometry& g = platform.geometry;
  for (const double value : g.p_BoBi_B.reshaped()) {
    mix(value);
  }
  for (const double value : g.p_PoPi_P.reshaped()) {
    mix(value);
  }
  mix(g.hgt);
  for (const double value : platform.mass.inertia_P) {
    mix(value);
  }
  mix(platform.mass.mass_dynamics);
  mix(platform.mass.gravity);
  const ServoParameters& s = plan.loop.servo;
  const HydraulicParameters& h = s.hydraulic;
  for (const double value :
       {h.piston_area_in2, h.supply_pressure_psi, h.bulk_modulus_psi, h.total_volume_in3,
        h.leakage_in3_per_s_psi, h.valve_gain, h.valve_bandwidth_hz, h.force_gain_per_lb,
        h.force_limit_lb, h.mid_stroke_length_in.value_or(-1.0),
        h.relief_pressure_psi.value_or(-1.0)}) {
    mix(value);
  }
  return fmt::format(
      "scheme {} feedforward {} integral {} frequency {} damping {} actuator {} bandwidth {} "
      "force {},{} rtol {} atol {} interval {} band {} period {} rms {} mean {} platform {:016x}",
      static_cast<int>(s.scheme), static_cast<int>(s.feedforward), s.integral,
      s.natural_frequency_hz, s.damping, static_cast<int>(s.actuator), s.actuator_bandwidth_hz,
      s.force_min_lb, s.force_max_lb, plan.loop.relative_tolerance, plan.loop.absolute_tolerance,
      plan.identification.sample_interval_s, plan.identification.band_hz,
      plan.identification.period_s, fmt::join(plan.identification.rms, ","),
      fmt::join(plan.identification.mean_pose, ","), hash);
}

Result<void> write_response_model(const std::string& path, const sim::FrequencyResponse& response,
                                  const std::string& key) {
  Result<FilePointer> file = open_for_writing(path);
  if (!file) {
    return file.error();
  }
  fmt::print(file->get(), "{}\n{}{}\n", kModelFirstLine, kKeyPrefix, key);
  std::vector<io::Column> columns = {{"F", "Hz", 6}};
  for (const std::string_view part : {"re", "im", "coh"}) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        columns.push_back({element_title(i, j, part), ""});
      }
    }
  }
  {
    io::TableWriter writer(file->get(), io::OutputFormat::kCsv, columns);
    std::vector<io::Cell> cells;
    for (std::size_t k = 0; k < response.frequency_hz.size(); ++k) {
      cells.assign(1, response.frequency_hz[k]);
      for (int part = 0; part < 3; ++part) {
        for (int i = 0; i < 6; ++i) {
          for (int j = 0; j < 6; ++j) {
            const std::complex<double> h = response.response[k](i, j);
            cells.emplace_back(part == 0   ? h.real()
                               : part == 1 ? h.imag()
                                           : response.coherence[k](i, j));
          }
        }
      }
      writer.write_row(cells);
    }
    writer.finish();
    if (writer.failed()) {
      io::note_write_failure(file->get(), writer.error_number());
    }
  }
  return close_written(std::move(*file), path);
}

Result<sim::FrequencyResponse> read_response_model(const std::string& path,
                                                   const std::string& key) {
  FilePointer file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) {
    return Error{fmt::format("cannot open \"{}\": {}", path, std::strerror(errno))};
  }
  char line[4096];
  std::string first;
  std::string second;
  if (std::fgets(line, sizeof line, file.get()) != nullptr) {
    first = line;
  }
  if (std::fgets(line, sizeof line, file.get()) != nullptr) {
    second = line;
  }
  while (!first.empty() && (first.back() == '\n' || first.back() == '\r')) {
    first.pop_back();
  }
  while (!second.empty() && (second.back() == '\n' || second.back() == '\r')) {
    second.pop_back();
  }
  if (first != kModelFirstLine || second.rfind(kKeyPrefix, 0) != 0) {
    return Error{fmt::format("\"{}\" is not a response model of tmbs replay", path)};
  }
  if (second.substr(kKeyPrefix.size()) != key) {
    return Error{fmt::format(
        "\"{}\" was identified for another loop, platform or target band ({}); this replay "
        "needs {} (remove the file to identify it again)",
        path, second.substr(kKeyPrefix.size()), key)};
  }
  io::CsvReader reader(file.get());
  sim::FrequencyResponse response;
  bool header = true;
  while (true) {
    const io::CsvReadStatus status = reader.next();
    if (status == io::CsvReadStatus::kEnd) {
      break;
    }
    if (status == io::CsvReadStatus::kError) {
      return Error{fmt::format("\"{}\": {}", path, reader.error())};
    }
    const auto fields = reader.fields();
    if (fields.size() != 1 + 3 * 36) {
      return Error{fmt::format("\"{}\": line {}: {} fields, a response model has {}", path,
                               reader.line() + 2, fields.size(), 1 + 3 * 36)};
    }
    if (header) {
      header = false;
      continue;
    }
    std::array<double, 1 + 3 * 36> values{};
    for (std::size_t c = 0; c < values.size(); ++c) {
      if (io::parse_number(fields[c], values[c]) != io::NumberParse::kOk ||
          !std::isfinite(values[c])) {
        return Error{fmt::format("\"{}\": line {}, field {}: not a finite number", path,
                                 reader.line() + 2, c + 1)};
      }
    }
    if (!response.frequency_hz.empty() && !(values[0] > response.frequency_hz.back())) {
      return Error{
          fmt::format("\"{}\": line {}: the frequencies must increase", path, reader.line() + 2)};
    }
    response.frequency_hz.push_back(values[0]);
    sim::Matrix6cd H;
    Matrix6d coherence;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const auto at = static_cast<std::size_t>(1 + 6 * i + j);
        H(i, j) = {values[at], values[at + 36]};
        coherence(i, j) = values[at + 72];
      }
    }
    response.response.push_back(H);
    response.coherence.push_back(coherence);
  }
  if (response.frequency_hz.empty()) {
    return Error{fmt::format("\"{}\": no frequencies", path)};
  }
  response.band_hz = response.frequency_hz.back();
  return response;
}

}  // namespace tmbs::app
