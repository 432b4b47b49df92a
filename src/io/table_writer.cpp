#include "tmbs/io/table_writer.hpp"

#include "tmbs/io/output.hpp"

#include "tmbs/io/messages.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <iterator>

namespace tmbs::io {
namespace {

constexpr std::size_t kFlushBytes = 1 << 16;
constexpr std::size_t kMinTextWidth = 12;

std::string column_title(const Column& column) {
  return column.unit.empty() ? column.name : column.name + " [" + column.unit + "]";
}

/// CSV field quoting (RFC 4180): quote fields holding a comma, a quote or a line break.
void append_csv_field(fmt::memory_buffer& buffer, std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    buffer.append(text);
    return;
  }
  buffer.push_back('"');
  for (const char c : text) {
    if (c == '"') {
      buffer.push_back('"');
    }
    buffer.push_back(c);
  }
  buffer.push_back('"');
}

void append_json_string(fmt::memory_buffer& buffer, std::string_view text) {
  buffer.push_back('"');
  while (!text.empty()) {
    const char c = text.front();
    const auto byte = static_cast<unsigned char>(c);
    const std::size_t length = utf8_sequence_length(text);
    if (length == 0) {
      // Not UTF-8 (JSON must be): the byte becomes U+FFFD, the replacement character.
      buffer.append(std::string_view("\\ufffd"));
      text.remove_prefix(1);
      continue;
    }
    if (c == '"' || c == '\\') {
      buffer.push_back('\\');
      buffer.push_back(c);
    } else if (byte < 0x20 || byte == 0x7F) {
      fmt::format_to(std::back_inserter(buffer), "\\u{:04x}", static_cast<unsigned>(byte));
    } else {
      buffer.append(text.substr(0, length));
    }
    text.remove_prefix(length);
  }
  buffer.push_back('"');
}

}  // namespace

bool parse_output_format(std::string_view name, OutputFormat& format) {
  if (name == "text") {
    format = OutputFormat::kText;
  } else if (name == "csv") {
    format = OutputFormat::kCsv;
  } else if (name == "json") {
    format = OutputFormat::kJson;
  } else {
    return false;
  }
  return true;
}

TableWriter::TableWriter(std::FILE* out, OutputFormat format, std::vector<Column> columns)
    : out_(out), format_(format), columns_(std::move(columns)) {
  text_widths_.reserve(columns_.size());
  for (const Column& column : columns_) {
    text_widths_.push_back(std::max(kMinTextWidth, column_title(column).size()));
  }
}

TableWriter::~TableWriter() { finish(); }

void TableWriter::write_header() {
  header_written_ = true;
  switch (format_) {
    case OutputFormat::kText:
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        fmt::format_to(std::back_inserter(buffer_), "{}{:>{}}", i == 0 ? "" : " ",
                       column_title(columns_[i]), text_widths_[i]);
      }
      buffer_.push_back('\n');
      break;
    case OutputFormat::kCsv:
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        if (i > 0) {
          buffer_.push_back(',');
        }
        append_csv_field(buffer_, column_title(columns_[i]));
      }
      buffer_.push_back('\n');
      break;
    case OutputFormat::kJson:
      buffer_.push_back('[');
      break;
  }
}

void TableWriter::write_cell_text(const Cell& cell, std::size_t column) {
  const std::size_t width = text_widths_[column];
  if (const auto* value = std::get_if<double>(&cell)) {
    if (columns_[column].text_exponent) {
      fmt::format_to(std::back_inserter(buffer_), "{:>{}.{}e}", *value, width,
                     columns_[column].text_decimals);
    } else {
      fmt::format_to(std::back_inserter(buffer_), "{:>{}.{}f}", *value, width,
                     columns_[column].text_decimals);
    }
  } else if (const auto* integer = std::get_if<long long>(&cell)) {
    fmt::format_to(std::back_inserter(buffer_), "{:>{}}", *integer, width);
  } else if (const auto* flag = std::get_if<bool>(&cell)) {
    fmt::format_to(std::back_inserter(buffer_), "{:>{}}", *flag ? "yes" : "no", width);
  } else {
    fmt::format_to(std::back_inserter(buffer_), "{:>{}}", std::get<std::string_view>(cell), width);
  }
}

void TableWriter::write_cell_data(const Cell& cell) {
  const bool json = format_ == OutputFormat::kJson;
  if (const auto* value = std::get_if<double>(&cell)) {
    if (json && *value == 0.0 && std::signbit(*value)) {
      // "-0" is an integer to JSON readers (nlohmann-json reads it as 0): keep the sign.
      buffer_.append(std::string_view("-0.0"));
    } else if (json && !std::isfinite(*value)) {
      buffer_.append(std::string_view("null"));  // JSON has no NaN or infinity
    } else {
      append_shortest(buffer_, *value);
    }
  } else if (const auto* integer = std::get_if<long long>(&cell)) {
    fmt::format_to(std::back_inserter(buffer_), "{}", *integer);
  } else if (const auto* flag = std::get_if<bool>(&cell)) {
    buffer_.append(*flag ? std::string_view("true") : std::string_view("false"));
  } else if (json) {
    append_json_string(buffer_, std::get<std::string_view>(cell));
  } else {
    append_csv_field(buffer_, std::get<std::string_view>(cell));
  }
}

void TableWriter::write_row(const std::vector<Cell>& cells) { write_row(cells.data()); }

void TableWriter::write_row(const Cell* cells) {
  if (!header_written_) {
    write_header();
  }
  switch (format_) {
    case OutputFormat::kText:
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        if (i > 0) {
          buffer_.push_back(' ');
        }
        write_cell_text(cells[i], i);
      }
      buffer_.push_back('\n');
      break;
    case OutputFormat::kCsv:
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        if (i > 0) {
          buffer_.push_back(',');
        }
        write_cell_data(cells[i]);
      }
      buffer_.push_back('\n');
      break;
    case OutputFormat::kJson:
      buffer_.append(std::string_view(any_row_ ? ",\n  {" : "\n  {"));
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        if (i > 0) {
          buffer_.append(std::string_view(", "));
        }
        append_json_string(buffer_, columns_[i].name);
        buffer_.append(std::string_view(": "));
        write_cell_data(cells[i]);
      }
      buffer_.push_back('}');
      break;
  }
  any_row_ = true;
  flush_if_full();
}

void TableWriter::flush_if_full() {
  if (buffer_.size() >= kFlushBytes) {
    flush();
  }
}

void TableWriter::flush() {
  if (failed_) {
    buffer_.clear();  // after a failed write nothing more is written
    return;
  }
  if (!write_whole(out_, std::string_view(buffer_.data(), buffer_.size()))) {
    failed_ = true;
    error_number_ = errno;
    note_write_failure(out_, error_number_);  // for finish_output, whoever calls it
  }
  buffer_.clear();
}

void TableWriter::finish() {
  if (finished_) {
    return;
  }
  finished_ = true;
  if (!header_written_) {
    write_header();
  }
  if (format_ == OutputFormat::kJson) {
    buffer_.append(std::string_view(any_row_ ? "\n]\n" : "]\n"));
  }
  flush();
}

bool write_whole(std::FILE* out, std::string_view text) {
  // Whatever stdio holds goes first, so that the order of the output is kept.
  if (std::fflush(out) != 0 || std::ferror(out) != 0) {
    return false;
  }
  const int fd = ::fileno(out);
  if (fd < 0) {  // a stream without a descriptor (fmemopen, fopencookie): through stdio
    return std::fwrite(text.data(), 1, text.size(), out) == text.size() && std::fflush(out) == 0 &&
           std::ferror(out) == 0;
  }
  while (!text.empty()) {
    const ::ssize_t written = ::write(fd, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) {
        continue;
      }
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

}  // namespace tmbs::io
