#include "tmbs/io/batch_input.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <optional>

#include <fmt/format.h>

#include "tmbs/io/units.hpp"

namespace tmbs::io {
namespace {

std::string source_name(const std::string& path) {
  return path == "-" ? std::string("standard input") : "\"" + path + "\"";
}

std::string titles_of(const CsvHeader& header) {
  std::string titles;
  for (std::size_t column = 0; column < header.size(); ++column) {
    titles += (column == 0 ? "" : ",") + header.title(column);
  }
  return titles;
}

/// "the header has no column EUx" and, when a title is one or two letters from it, "(the
/// header has "EUq": did you mean EUx?)".
std::string missing_column(const CsvHeader& header, std::string_view name,
                           std::span<const std::string_view> taken) {
  std::string text = fmt::format("the header has no column {}", name);
  if (const auto near = header.nearest(name, taken)) {
    text += fmt::format(" (the header has \"{}\": did you mean {}?)", header.title(*near), name);
  }
  return text;
}

/// Where a group of six columns is in the header, and how each converts to tmbs's units.
struct GroupColumns {
  std::array<std::size_t, 6> column{};
  std::array<UnitScale, 6> scale{};
  std::array<bool, 6> implicit_radians{};  // an angle column without a unit, without --degrees
};

/// The columns of `group` in `header` (marked in `used`), none when the header has none of them
/// and the group's option gives the values, or what is wrong: a column missing, repeated, with
/// a unit tmbs does not read, or given both as columns and by the option.
Result<std::optional<GroupColumns>> group_columns(const CsvHeader& header, const InputGroup& group,
                                                  const std::string& source, bool degrees,
                                                  std::vector<bool>& used) {
  std::size_t found = 0;
  for (const std::string_view name : group.columns) {
    found += header.find(name) ? std::size_t{1} : std::size_t{0};
  }
  if (found == 0) {
    if (!group.value) {
      return Error{fmt::format("input {}: {} (columns {} are needed, or {}); found: {}",
                               source_name(source),
                               missing_column(header, group.columns.front(), group.columns),
                               fmt::join(group.columns, ","), group.option, titles_of(header))};
    }
    return std::optional<GroupColumns>();
  }
  if (group.value) {
    std::vector<std::string_view> present;
    for (const std::string_view name : group.columns) {
      if (header.find(name)) {
        present.push_back(name);
      }
    }
    return Error{fmt::format("input {} has {} {} and {} is given too: give one or the other",
                             source_name(source), present.size() == 1 ? "column" : "columns",
                             fmt::join(present, ","), group.option)};
  }
  GroupColumns columns;
  for (std::size_t k = 0; k < 6; ++k) {
    const std::string_view name = group.columns[k];
    const auto column = header.find(name);
    if (!column) {
      return Error{fmt::format("input {}: {}", source_name(source),
                               missing_column(header, name, group.columns))};
    }
    if (header.count(name) > 1) {
      return Error{
          fmt::format("input {}: column {} appears more than once", source_name(source), name)};
    }
    // A unit tmbs knows for the quantity is converted; any other is refused.
    const std::string_view unit = column_unit(header.title(*column));
    const Quantity quantity = quantity_of_column(name);
    const Result<UnitScale> scale = input_scale(quantity, unit, degrees, header.title(*column));
    if (!scale) {
      return Error{fmt::format("input {}: {}", source_name(source), scale.message())};
    }
    columns.scale[k] = *scale;
    columns.implicit_radians[k] = quantity == Quantity::kAngle && unit.empty() && !degrees;
    columns.column[k] = *column;
    used[*column] = true;
  }
  return std::optional<GroupColumns>(columns);
}

}  // namespace

Result<std::unique_ptr<BatchInput>> BatchInput::open(const std::string& path,
                                                     std::span<const InputGroup> groups,
                                                     bool degrees) {
  std::unique_ptr<BatchInput> input(new BatchInput());
  input->groups_.assign(groups.begin(), groups.end());
  input->group_columns_.resize(groups.size());
  input->group_scales_.assign(groups.size(), {});
  input->group_implicit_radians_.assign(groups.size(), {});
  input->group_from_file_.assign(groups.size(), false);
  // The options' angles: in degrees with --degrees, else radians (noted when beyond 2 pi).
  for (InputGroup& group : input->groups_) {
    if (group.value) {
      option_in_tmbs_units(std::span<double>(group.value->data(), 6), group.columns, degrees,
                           group.option);
    }
  }
  const InputGroup* missing = nullptr;
  for (const InputGroup& group : groups) {
    if (!group.value && missing == nullptr) {
      missing = &group;
    }
  }
  // Without --input, piped input is read when an option is missing.
  const bool implicit_stdin = path.empty() && missing != nullptr && ::isatty(STDIN_FILENO) != 1;
  if (path.empty() && !implicit_stdin) {
    if (missing != nullptr) {
      return Error{fmt::format("give {} or --input FILE", missing->option)};
    }
    return input;
  }
  const std::string source = implicit_stdin ? std::string("-") : path;
  if (path == "-" || implicit_stdin) {
    input->file_ = stdin;
  } else {
    input->file_ = std::fopen(path.c_str(), "rb");
    if (input->file_ == nullptr) {
      return Error{fmt::format("cannot open input \"{}\": {}", path, std::strerror(errno))};
    }
    input->owns_file_ = true;
  }
  input->reader_ = std::make_unique<CsvReader>(input->file_);
  const CsvReadStatus status = input->reader_->next();
  if (status == CsvReadStatus::kError) {
    return Error{fmt::format("input {}: {}", source_name(source), input->reader_->error())};
  }
  if (status == CsvReadStatus::kEnd && implicit_stdin) {
    return Error{fmt::format("give {} or --input FILE (standard input is empty)", missing->option)};
  }
  if (status == CsvReadStatus::kEnd) {
    return Error{fmt::format("input {}: no header row (the first row names the columns, e.g. {})",
                             source_name(source), fmt::join(groups.front().columns, ","))};
  }
  input->header_ = CsvHeader(input->reader_->fields());
  const CsvHeader& header = input->header_;
  std::vector<bool> used(header.size(), false);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Result<std::optional<GroupColumns>> columns =
        group_columns(header, groups[g], source, degrees, used);
    if (!columns) {
      return columns.error();
    }
    if (*columns) {
      input->group_columns_[g] = (*columns)->column;
      input->group_scales_[g] = (*columns)->scale;
      input->group_implicit_radians_[g] = (*columns)->implicit_radians;
      input->group_from_file_[g] = true;
    }
  }
  for (std::size_t column = 0; column < header.size(); ++column) {
    if (!used[column]) {
      input->passthrough_columns_.push_back(column);
      input->passthrough_titles_.push_back(header.title(column));
    }
  }
  input->passthrough_.resize(input->passthrough_columns_.size());
  if (const auto status_column = header.find("status"); status_column && !used[*status_column]) {
    input->status_column_ = *status_column;
  }
  return input;
}

BatchInput::~BatchInput() {
  if (owns_file_ && file_ != nullptr) {
    std::fclose(file_);
  }
}

BatchInput::Status BatchInput::next(std::span<Vector6d> values) {
  if (!reader_) {
    if (options_row_done_) {
      return Status::kEnd;
    }
    options_row_done_ = true;
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      values[g] = *groups_[g].value;
    }
    return Status::kRow;
  }
  switch (reader_->next()) {
    case CsvReadStatus::kEnd:
      return Status::kEnd;
    case CsvReadStatus::kError:
      error_ = reader_->error();
      return Status::kError;
    case CsvReadStatus::kRecord:
      break;
  }
  const auto fields = reader_->fields();
  if (fields.size() != header_.size()) {
    error_ = fmt::format("line {}: {} fields, but the header has {} columns", reader_->line(),
                         fields.size(), header_.size());
    return Status::kError;
  }
  for (std::size_t p = 0; p < passthrough_columns_.size(); ++p) {
    passthrough_[p] = fields[passthrough_columns_[p]];
  }
  if (status_column_) {
    if (const std::string_view status = trim_field(fields[*status_column_]); status != "ok") {
      error_ = fmt::format("the input row failed: {}", status);
      return Status::kFailedRow;
    }
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    if (!group_from_file_[g]) {
      values[g] = *groups_[g].value;
      continue;
    }
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string_view field = fields[group_columns_[g][k]];
      const NumberParse result = parse_number(field, values[g](static_cast<Eigen::Index>(k)));
      if (result == NumberParse::kNonFinite) {
        // nan or inf, as tmbs writes a failed row's numbers: the row failed upstream.
        error_ = fmt::format("the input's {} is {}", groups_[g].columns[k], trim_field(field));
        return Status::kFailedRow;
      }
      if (result != NumberParse::kOk) {
        error_ = fmt::format("line {}, column {}: {}", reader_->line(), groups_[g].columns[k],
                             describe_number_failure(result, field));
        return Status::kError;
      }
      double& value = values[g](static_cast<Eigen::Index>(k));
      value = group_scales_[g][k](value);
      if (group_implicit_radians_[g][k] && radians_note_due(value)) {
        note_angle_in_radians(value,
                              fmt::format("line {}, {}", reader_->line(), groups_[g].columns[k]));
      }
    }
  }
  return Status::kRow;
}

}  // namespace tmbs::io
