#include "tmbs/io/table_writer.hpp"

#include "tmbs/io/messages.hpp"
#include "tmbs/io/output.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <numeric>

namespace tmbs::io {
namespace {

constexpr std::size_t kFlushBytes = 1 << 16;
constexpr std::size_t kMinTextWidth = 12;

std::string column_title(const Column& column) {
  return column.unit.empty() ? column.name : column.name + " [" + column.unit + "]";
}

/// The width of text on a terminal: its UTF-8 characters (the bytes that do not continue one).
std::size_t text_width(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

/// `text` right-aligned in `width` characters.
void append_padded(fmt::memory_buffer& out, std::string_view text, std::size_t width) {
  for (std::size_t used = text_width(text); used < width; ++used) {
    out.push_back(' ');
  }
  out.append(text);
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

bool keep_columns = false;  // keep_text_columns
}  // namespace

std::size_t text_width_limit(std::FILE* out) {
  if (const char* columns = std::getenv("COLUMNS"); columns != nullptr && *columns != '\0') {
    char* end = nullptr;
    if (const long width = std::strtol(columns, &end, 10);
        *end == '\0' && width > 0 && width < 100000) {
      return static_cast<std::size_t>(width);
    }
  }
  const int fd = out == nullptr ? -1 : ::fileno(out);
  struct winsize size {};
  const bool tty = fd >= 0 && ::isatty(fd) == 1 && ::ioctl(fd, TIOCGWINSZ, &size) == 0;
  return tty ? size.ws_col : 0;  // (0 from a terminal that does not know: no limit)
}

void keep_text_columns() { keep_columns = true; }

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

TableWriter::TableWriter(std::FILE* out, OutputFormat format, std::vector<Column> columns,
                         std::vector<std::size_t> shown)
    : out_(out), format_(format), columns_(std::move(columns)), shown_(std::move(shown)) {
  std::erase_if(shown_, [this](std::size_t column) { return column >= columns_.size(); });
  if (shown_.empty()) {
    shown_.resize(columns_.size());
    std::iota(shown_.begin(), shown_.end(), std::size_t{0});
  }
  status_column_ = status_column(columns_);
  text_widths_.reserve(shown_.size());
  for (const std::size_t column : shown_) {
    text_widths_.push_back(std::max(kMinTextWidth, text_width(column_title(columns_[column]))));
  }
}

TableWriter::~TableWriter() { finish(); }

void TableWriter::write_header() {
  header_written_ = true;
  switch (format_) {
    case OutputFormat::kText:
      for (std::size_t i = 0; i < shown_.size(); ++i) {
        if (i > 0) {
          buffer_.push_back(' ');
        }
        append_padded(buffer_, column_title(columns_[shown_[i]]), text_widths_[i]);
      }
      buffer_.push_back('\n');
      break;
    case OutputFormat::kCsv:
      for (std::size_t i = 0; i < shown_.size(); ++i) {
        if (i > 0) {
          buffer_.push_back(',');
        }
        append_csv_field(buffer_, column_title(columns_[shown_[i]]));
      }
      buffer_.push_back('\n');
      break;
    case OutputFormat::kJson:
      buffer_.push_back('[');
      break;
  }
}

void TableWriter::append_cell_text(fmt::memory_buffer& out, const Cell& cell,
                                   std::size_t column) const {
  const Column& info = columns_[column];
  if (const auto* value = std::get_if<double>(&cell)) {
    const double shown = *value * info.scale;
    if (info.text_exponent) {
      fmt::format_to(std::back_inserter(out), "{:.{}e}", shown, info.text_decimals);
    } else {
      fmt::format_to(std::back_inserter(out), "{:.{}f}", shown, info.text_decimals);
    }
  } else if (const auto* integer = std::get_if<long long>(&cell)) {
    fmt::format_to(std::back_inserter(out), "{}", *integer);
  } else if (const auto* flag = std::get_if<bool>(&cell)) {
    out.append(*flag ? std::string_view("yes") : std::string_view("no"));
  } else if (std::holds_alternative<NoValue>(cell)) {
    out.push_back('-');
  } else {
    out.append(std::get<std::string_view>(cell));
  }
}

void TableWriter::append_text_row(const std::string_view* texts) {
  for (std::size_t i = 0; i < shown_.size(); ++i) {
    if (i > 0) {
      buffer_.push_back(' ');
    }
    append_padded(buffer_, texts[i], text_widths_[i]);
  }
  buffer_.push_back('\n');
}

std::vector<std::size_t> TableWriter::fit_text_width() {
  const std::size_t limit = keep_columns ? 0 : text_width_limit(out_);
  const std::vector<std::size_t> kept = text_columns_within(columns_, shown_, text_widths_, limit);
  if (kept.size() < shown_.size()) {
    std::string left_out;
    for (std::size_t k = 0, next = 0; k < shown_.size(); ++k) {
      if (next < kept.size() && kept[next] == k) {
        ++next;
      } else {
        left_out += (left_out.empty() ? "" : ", ") + columns_[shown_[k]].name;
      }
    }
    message(
        "tmbs: {} of the {} columns fit in {} characters (COLUMNS or the terminal's width), "
        "without {}; --columns NAME,... chooses them, --format csv writes every one",
        kept.size(), shown_.size(), limit, left_out);
    // (kept is increasing: each column moves to its new place, or stays)
    for (std::size_t k = 0; k < kept.size(); ++k) {
      shown_[k] = shown_[kept[k]];
      text_widths_[k] = text_widths_[kept[k]];
    }
    shown_.resize(kept.size());
    text_widths_.resize(kept.size());
  }
  return kept;
}

void TableWriter::settle_text() {
  text_settled_ = true;
  const std::size_t count = shown_.size();
  const std::string_view held(held_text_.data(), held_text_.size());
  std::vector<std::string_view> texts(held_ends_.size());
  for (std::size_t k = 0, start = 0; k < held_ends_.size(); start = held_ends_[k++]) {
    texts[k] = held.substr(start, held_ends_[k] - start);
    text_widths_[k % count] = std::max(text_widths_[k % count], text_width(texts[k]));
  }
  const std::vector<std::size_t> kept = fit_text_width();
  write_header();
  std::vector<std::string_view> row(kept.size());
  for (std::size_t k = 0; k < texts.size(); k += count) {
    for (std::size_t i = 0; i < kept.size(); ++i) {
      row[i] = texts[k + kept[i]];
    }
    append_text_row(row.data());
  }
  held_text_.clear();
  held_ends_.clear();
  held_ends_.shrink_to_fit();
}

void TableWriter::write_cell_data(const Cell& cell, double scale) {
  const bool json = format_ == OutputFormat::kJson;
  if (const auto* scaled = std::get_if<double>(&cell)) {
    const double value_storage = *scaled * scale;
    const double* value = &value_storage;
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
  } else if (std::holds_alternative<NoValue>(cell)) {
    if (json) {
      buffer_.append(std::string_view("null"));
    }  // CSV: an empty field
  } else if (json) {
    append_json_string(buffer_, std::get<std::string_view>(cell));
  } else {
    append_csv_field(buffer_, std::get<std::string_view>(cell));
  }
}

namespace {

std::atomic<long long>& non_finite_row_count() {
  static std::atomic<long long> count{0};
  return count;
}

}  // namespace

long long non_finite_rows() { return non_finite_row_count().load(); }

std::size_t status_column(const std::vector<Column>& columns) {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].name == "status") {
      return c;
    }
  }
  return columns.size();
}

std::string non_finite_status(const std::vector<Column>& columns, const Cell* cells,
                              std::size_t status) {
  if (status >= columns.size()) {
    return {};
  }
  const auto* word = std::get_if<std::string_view>(&cells[status]);
  if (word == nullptr || *word != "ok") {
    return {};
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (const auto* value = std::get_if<double>(&cells[c]); value && !std::isfinite(*value)) {
      return columns[c].name + " is not a finite number";
    }
  }
  return {};
}

void TableWriter::write_row(const std::vector<Cell>& cells) { write_row(cells.data()); }

void TableWriter::write_row(const Cell* cells) {
  if (status_column_ < columns_.size()) {
    if (std::string problem = non_finite_status(columns_, cells, status_column_);
        !problem.empty()) {
      guarded_.assign(cells, cells + columns_.size());
      guarded_status_ = std::move(problem);
      guarded_[status_column_] = std::string_view(guarded_status_);
      ++non_finite_row_count();
      cells = guarded_.data();
    }
  }
  if (format_ == OutputFormat::kText) {
    any_row_ = true;
    if (!text_settled_) {
      for (const std::size_t column : shown_) {
        append_cell_text(held_text_, cells[column], column);
        held_ends_.push_back(held_text_.size());
      }
      if (held_ends_.size() >= kTextProbeRows * shown_.size()) {
        settle_text();
        flush_if_full();
      }
      return;
    }
    for (std::size_t i = 0; i < shown_.size(); ++i) {
      if (i > 0) {
        buffer_.push_back(' ');
      }
      cell_text_.clear();
      append_cell_text(cell_text_, cells[shown_[i]], shown_[i]);
      append_padded(buffer_, std::string_view(cell_text_.data(), cell_text_.size()),
                    text_widths_[i]);
    }
    buffer_.push_back('\n');
    flush_if_full();
    return;
  }
  if (!header_written_) {
    write_header();
  }
  if (format_ == OutputFormat::kCsv) {
    // Room for the rest of the row's numbers and separators at once (one resize a row, not
    // two a number); other cells go through the buffer, and the room is made again.
    const auto make_room = [&](std::size_t size, std::size_t cells_left) {
      buffer_.resize(size + cells_left * (kShortestRoom + 1) + 1);
      return buffer_.data() + size;
    };
    char* out = make_room(buffer_.size(), shown_.size());
    for (std::size_t i = 0; i < shown_.size(); ++i) {
      if (i > 0) {
        *out++ = ',';
      }
      const Cell& cell = cells[shown_[i]];
      if (const auto* value = std::get_if<double>(&cell)) {
        out = write_shortest(out, *value * columns_[shown_[i]].scale);
        continue;
      }
      buffer_.resize(static_cast<std::size_t>(out - buffer_.data()));
      write_cell_data(cell);
      out = make_room(buffer_.size(), shown_.size() - i);
    }
    *out++ = '\n';
    buffer_.resize(static_cast<std::size_t>(out - buffer_.data()));
  } else {
    buffer_.append(std::string_view(any_row_ ? ",\n  {" : "\n  {"));
    for (std::size_t i = 0; i < shown_.size(); ++i) {
      if (i > 0) {
        buffer_.append(std::string_view(", "));
      }
      append_json_string(buffer_, columns_[shown_[i]].name);
      buffer_.append(std::string_view(": "));
      write_cell_data(cells[shown_[i]], columns_[shown_[i]].scale);
    }
    buffer_.push_back('}');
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
  if (format_ == OutputFormat::kText && !text_settled_ && !held_ends_.empty()) {
    settle_text();  // the rows so far set the widths: they go out now
  }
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
  if (format_ == OutputFormat::kText && !text_settled_) {
    settle_text();  // (the header, even of a table without rows)
  } else if (!header_written_) {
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
