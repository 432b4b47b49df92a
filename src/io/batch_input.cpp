#include "tmbs/io/batch_input.hpp"

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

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

}  // namespace

Result<std::unique_ptr<BatchInput>> BatchInput::open(const std::string& path,
                                                     std::span<const InputGroup> groups) {
  std::unique_ptr<BatchInput> input(new BatchInput());
  input->groups_.assign(groups.begin(), groups.end());
  input->group_columns_.resize(groups.size());
  input->group_from_file_.assign(groups.size(), false);
  if (path.empty()) {
    for (const InputGroup& group : groups) {
      if (!group.value) {
        return Error{fmt::format("give {} or --input FILE", group.option)};
      }
    }
    return input;
  }
  if (path == "-") {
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
    return Error{fmt::format("input {}: {}", source_name(path), input->reader_->error())};
  }
  if (status == CsvReadStatus::kEnd) {
    return Error{fmt::format("input {}: no header row (the first row names the columns, e.g. {})",
                             source_name(path), fmt::join(groups.front().columns, ","))};
  }
  input->header_ = CsvHeader(input->reader_->fields());
  const CsvHeader& header = input->header_;
  std::vector<bool> used(header.size(), false);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const InputGroup& group = groups[g];
    std::size_t found = 0;
    for (const std::string_view name : group.columns) {
      found += header.find(name) ? std::size_t{1} : std::size_t{0};
    }
    if (found == 0) {
      if (!group.value) {
        return Error{fmt::format(
            "input {}: the header has no column {} (columns {} are needed, or {}); found: {}",
            source_name(path), group.columns.front(), fmt::join(group.columns, ","), group.option,
            titles_of(header))};
      }
      continue;
    }
    if (group.value) {
      return Error{fmt::format("input {} has columns {} and {} is given too: give one or the other",
                               source_name(path), fmt::join(group.columns, ","), group.option)};
    }
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string_view name = group.columns[k];
      const auto column = header.find(name);
      if (!column) {
        return Error{fmt::format("input {}: the header has no column {}", source_name(path), name)};
      }
      if (header.count(name) > 1) {
        return Error{
            fmt::format("input {}: column {} appears more than once", source_name(path), name)};
      }
      input->group_columns_[g][k] = *column;
      used[*column] = true;
    }
    input->group_from_file_[g] = true;
  }
  for (std::size_t column = 0; column < header.size(); ++column) {
    if (!used[column]) {
      input->passthrough_columns_.push_back(column);
      input->passthrough_titles_.push_back(header.title(column));
    }
  }
  input->passthrough_.resize(input->passthrough_columns_.size());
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
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    if (!group_from_file_[g]) {
      values[g] = *groups_[g].value;
      continue;
    }
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string_view field = fields[group_columns_[g][k]];
      const NumberParse result = parse_number(field, values[g](static_cast<Eigen::Index>(k)));
      if (result != NumberParse::kOk) {
        error_ = fmt::format("line {}, column {}: {}", reader_->line(), groups_[g].columns[k],
                             describe_number_failure(result, field));
        return Status::kError;
      }
    }
  }
  for (std::size_t p = 0; p < passthrough_columns_.size(); ++p) {
    passthrough_[p] = fields[passthrough_columns_[p]];
  }
  return Status::kRow;
}

}  // namespace tmbs::io
