#pragma once
/// \file
/// `tmbs trajectory`'s input: a CSV file (or standard input) whose header names the time, the
/// pose and, where given, the exact rates and accelerations, in the header's units; the other
/// columns are passed through. Each row is read as a sample in s, rad and in.

#include <array>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/app/trajectory_engine.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs::cli {

/// The input line of a sample and its passed-through fields, kept until its row is written.
struct PendingRow {
  std::size_t line = 0;
  std::string passthrough;              // the passed-through fields, back to back
  std::vector<std::size_t> field_ends;  // where each field ends in `passthrough`
};

/// A sample as read from a row.
struct ReadSample {
  double time_s = 0.0;
  Pose pose;
  app::ExactMotion exact;  // w, V, w', A where the input gives them
};

/// The input of one run: its reader, the columns it reads and how each is scaled.
class TrajectoryInput {
 public:
  TrajectoryInput() = default;
  ~TrajectoryInput();
  TrajectoryInput(const TrajectoryInput&) = delete;
  TrajectoryInput& operator=(const TrajectoryInput&) = delete;

  /// Opens `input` ("" or "-": standard input, refused on a terminal) and reads its header:
  /// the columns of the time and the pose (`degrees`: angles without a unit in degrees) and,
  /// unless `from_poses`, the exact rates and accelerations given; or an Error saying what is
  /// missing or wrong.
  Result<void> open(const std::string& input, bool degrees, bool from_poses);
  /// Reads the sample of a row's `fields` and keeps its line and passed-through fields in
  /// `row`; an Error naming the line and the column when a field is not a number.
  Result<void> read_sample(std::span<const std::string_view> fields, ReadSample& sample,
                           PendingRow& row);

  io::CsvReader& reader() { return *reader_; }
  /// Which parts of app::ExactMotion the header gives (and are read).
  const std::array<bool, 4>& exact_given() const { return exact_given_; }
  /// The header's columns that are passed through, in their order.
  const std::vector<std::size_t>& passthrough_columns() const { return passthrough_columns_; }
  /// The title of a header's column, as written.
  const std::string& title(std::size_t column) const { return titles_[column]; }

 private:
  Result<io::CsvHeader> read_header(const std::string& input);
  Result<void> find_sample_columns(const io::CsvHeader& header, std::vector<bool>& used);
  Result<void> find_exact_columns(const io::CsvHeader& header, std::vector<bool>& used);

  bool degrees_ = false;
  bool from_poses_ = false;
  std::FILE* file_ = nullptr;
  bool owns_file_ = false;
  std::unique_ptr<io::CsvReader> reader_;
  std::array<std::size_t, 7> sample_columns_{};
  std::array<io::UnitScale, 7> sample_scales_{};  // to s, rad, in from the header's units
  std::array<bool, 3> implicit_radians_{};        // EUx, EUy, EUz without a unit nor --degrees
  std::array<std::array<io::UnitScale, 3>, 4> exact_scales_{};
  std::array<std::optional<std::array<std::size_t, 3>>, 4> exact_columns_{};
  std::array<bool, 4> exact_given_{};
  std::vector<std::size_t> passthrough_columns_;
  std::size_t header_size_ = 0;      // the fields every row has
  std::vector<std::string> titles_;  // the header's titles, for messages
};

}  // namespace tmbs::cli
