// tmbs trajectory's input: the header's columns, their units, and the sample of each row.

#include "tmbs/cli/trajectory_input.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {
namespace {

/// The input columns: the time, the pose and the optional exact rates and accelerations.
constexpr std::array<std::string_view, 7> kSampleColumns = {"T", "EUx", "EUy", "EUz",
                                                            "X", "Y",   "Z"};
constexpr std::array<std::array<std::string_view, 3>, 4> kExactColumns = {{
    {"WX", "WY", "WZ"},     // w_BP_P [rad/s]
    {"VX", "VY", "VZ"},     // v_BPo_B [in/s]
    {"WDX", "WDY", "WDZ"},  // wd_BP_P [rad/s^2]
    {"AX", "AY", "AZ"},     // a_BPo_B [in/s^2]
}};

/// A column read as input appears once: a second X would be passed through unread.
Result<void> appears_once(const io::CsvHeader& header, std::string_view name) {
  if (header.count(name) > 1) {
    return Error{fmt::format("column {} appears more than once", name)};
  }
  return success();
}

/// A header's unit is converted where tmbs knows it for the column, refused otherwise.
Result<io::UnitScale> column_scale(const io::CsvHeader& header, std::string_view name,
                                   std::size_t column, bool degrees) {
  return io::input_scale(io::quantity_of_column(name), io::column_unit(header.title(column)),
                         degrees, header.title(column));
}

}  // namespace

TrajectoryInput::~TrajectoryInput() {
  if (owns_file_ && file_ != nullptr) {
    std::fclose(file_);
  }
}

Result<void> TrajectoryInput::open(const std::string& input, bool degrees, bool from_poses) {
  degrees_ = degrees;
  from_poses_ = from_poses;
  const Result<io::CsvHeader> header = read_header(input);
  if (!header) {
    return header.error();
  }
  header_size_ = header->size();
  std::vector<bool> used(header->size(), false);
  if (Result<void> found = find_sample_columns(*header, used); !found) {
    return found;
  }
  if (Result<void> found = find_exact_columns(*header, used); !found) {
    return found;
  }
  titles_.reserve(header->size());
  for (std::size_t c = 0; c < header->size(); ++c) {
    titles_.push_back(header->title(c));
    if (!used[c]) {
      passthrough_columns_.push_back(c);
    }
  }
  return success();
}

Result<io::CsvHeader> TrajectoryInput::read_header(const std::string& input) {
  // Without --input, piped input is read.
  if (input.empty() && ::isatty(STDIN_FILENO) == 1) {
    return Error{"--input FILE (or - for standard input) is required"};
  }
  if (input.empty() || input == "-") {
    file_ = stdin;
  } else {
    file_ = std::fopen(input.c_str(), "rb");
    if (file_ == nullptr) {
      return Error{fmt::format("cannot open the input \"{}\"", input)};
    }
    owns_file_ = true;
  }
  reader_ = std::make_unique<io::CsvReader>(file_);
  const io::CsvReadStatus status = reader_->next();
  if (status == io::CsvReadStatus::kError) {
    return Error{reader_->error()};  // the reader's messages name the line
  }
  if (status == io::CsvReadStatus::kEnd) {
    return Error{"the input has no header row (T, EUx, EUy, EUz, X, Y, Z)"};
  }
  return io::CsvHeader(reader_->fields());
}

Result<void> TrajectoryInput::find_sample_columns(const io::CsvHeader& header,
                                                  std::vector<bool>& used) {
  for (std::size_t k = 0; k < kSampleColumns.size(); ++k) {
    const std::optional<std::size_t> column = header.find(kSampleColumns[k]);
    if (!column) {
      const std::optional<std::size_t> near = header.nearest(kSampleColumns[k], kSampleColumns);
      return Error{fmt::format(
          "the input has no column {}{} (it needs T [s] and the pose EUx, EUy, EUz [rad], X, Y, "
          "Z [in])",
          kSampleColumns[k],
          near ? fmt::format(" (the header has \"{}\": did you mean {}?)", header.title(*near),
                             kSampleColumns[k])
               : std::string())};
    }
    const Result<io::UnitScale> scale = column_scale(header, kSampleColumns[k], *column, degrees_);
    if (!scale) {
      return scale.error();
    }
    if (auto single = appears_once(header, kSampleColumns[k]); !single) {
      return single;
    }
    sample_columns_[k] = *column;
    sample_scales_[k] = *scale;
    if (k >= 1 && k <= 3) {
      implicit_radians_[k - 1] = !degrees_ && io::column_unit(header.title(*column)).empty();
    }
    used[*column] = true;
  }
  return success();
}

Result<void> TrajectoryInput::find_exact_columns(const io::CsvHeader& header,
                                                 std::vector<bool>& used) {
  for (std::size_t g = 0; g < kExactColumns.size(); ++g) {
    std::array<std::size_t, 3> columns{};
    int found = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      if (const std::optional<std::size_t> column = header.find(kExactColumns[g][k])) {
        if (auto single = appears_once(header, kExactColumns[g][k]); !single) {
          return single;
        }
        columns[k] = *column;
        ++found;
      }
    }
    if (found != 0 && found != 3) {
      return Error{
          fmt::format("the input has only some of the columns {}, {}, {}: give all "
                      "three or none",
                      kExactColumns[g][0], kExactColumns[g][1], kExactColumns[g][2])};
    }
    if (found == 3 && !from_poses_) {
      for (std::size_t k = 0; k < 3; ++k) {
        const Result<io::UnitScale> scale =
            column_scale(header, kExactColumns[g][k], columns[k], degrees_);
        if (!scale) {
          return scale.error();
        }
        exact_scales_[g][k] = *scale;
      }
      exact_columns_[g] = columns;
      exact_given_[g] = true;
      for (const std::size_t column : columns) {
        used[column] = true;
      }
    }
  }
  return success();
}

Result<void> TrajectoryInput::read_sample(std::span<const std::string_view> fields,
                                          ReadSample& sample, PendingRow& row) {
  // Every row has the header's fields: a short or long row is misaligned data.
  if (fields.size() != header_size_) {
    return Error{fmt::format("line {}: {} fields, but the header has {} columns", reader_->line(),
                             fields.size(), header_size_)};
  }
  const auto number = [&](std::size_t column, double& value) -> Result<void> {
    const io::NumberParse parsed = io::parse_number(fields[column], value);
    if (parsed != io::NumberParse::kOk) {
      return Error{fmt::format("line {}, column {}: {}", reader_->line(), titles_[column],
                               io::describe_number_failure(parsed, fields[column]))};
    }
    return success();
  };
  row.line = reader_->line();
  Vector6d pose;
  if (auto parsed = number(sample_columns_[0], sample.time_s); !parsed) {
    return parsed;
  }
  sample.time_s = sample_scales_[0](sample.time_s);
  for (int k = 0; k < 6; ++k) {
    const auto column = static_cast<std::size_t>(k + 1);
    if (auto parsed = number(sample_columns_[column], pose(k)); !parsed) {
      return parsed;
    }
    pose(k) = sample_scales_[column](pose(k));
    if (k < 3 && implicit_radians_[column - 1] && io::radians_note_due(pose(k))) {
      io::note_angle_in_radians(pose(k),
                                fmt::format("line {}, {}", row.line, kSampleColumns[column]));
    }
  }
  sample.pose = Pose::from_vector(pose);
  for (std::size_t g = 0; g < exact_columns_.size(); ++g) {
    if (exact_columns_[g]) {
      for (std::size_t k = 0; k < 3; ++k) {
        if (auto parsed = number((*exact_columns_[g])[k], sample.exact[g](static_cast<int>(k)));
            !parsed) {
          return parsed;
        }
        double& value = sample.exact[g](static_cast<int>(k));
        value = exact_scales_[g][k](value);
      }
    }
  }
  if (row.field_ends.capacity() < passthrough_columns_.size()) {
    row.field_ends.reserve(passthrough_columns_.size());
  }
  row.passthrough.clear();
  row.field_ends.clear();
  for (const std::size_t column : passthrough_columns_) {
    if (column < fields.size()) {
      row.passthrough.append(fields[column]);
    }
    row.field_ends.push_back(row.passthrough.size());
  }
  return success();
}

}  // namespace tmbs::cli
