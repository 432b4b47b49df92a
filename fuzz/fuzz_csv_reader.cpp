// libFuzzer target: the CSV row reader over arbitrary bytes, read both from memory and from a
// FILE* (fmemopen); the two paths must give the same records, the same errors at the same
// lines, and every field must parse as a number or be refused without a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/io/csv_reader.hpp"

namespace {

using tmbs::io::CsvReader;
using tmbs::io::CsvReadStatus;

void check(bool condition) {
  if (!condition) {
    std::abort();
  }
}

struct Record {
  CsvReadStatus status;
  std::size_t line;
  std::vector<std::string> fields;
  std::string error;
  bool operator==(const Record&) const = default;
};

std::vector<Record> read_all(CsvReader& reader, std::size_t limit) {
  std::vector<Record> records;
  for (std::size_t n = 0; n <= limit; ++n) {
    Record record{reader.next(), reader.line(), {}, {}};
    if (record.status == CsvReadStatus::kRecord) {
      for (const std::string_view field : reader.fields()) {
        record.fields.emplace_back(field);
        double value = 0.0;
        (void)tmbs::io::parse_number(field, value);
        (void)tmbs::io::column_name(field);
        (void)tmbs::io::column_unit(field);
      }
      if (records.empty()) {
        const tmbs::io::CsvHeader header(reader.fields());
        check(header.size() == reader.fields().size());
      }
    } else {
      record.error = reader.error();
      check(record.status == CsvReadStatus::kEnd || !record.error.empty());
    }
    const bool done = record.status != CsvReadStatus::kRecord;
    records.push_back(std::move(record));
    if (done) {
      return records;
    }
  }
  std::abort();  // more records than bytes: the reader did not advance
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  // A small record cap so that the too-long path is reached by short inputs.
  const std::size_t max_record_bytes = std::size_t{1} + data[0] % 128 * 4;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  CsvReader from_memory(std::string_view(bytes), max_record_bytes);
  const std::vector<Record> memory_records = read_all(from_memory, bytes.size());
  // The file path allocates its 1 MiB buffer per reader: compare it on half of the inputs
  // (the top bit of the first byte) to keep the executions fast.
  if (bytes.empty() || (data[0] & 0x80U) == 0) {
    return 0;  // (fmemopen of an empty buffer is not portable)
  }
  std::string file_bytes = bytes;
  std::FILE* file = fmemopen(file_bytes.data(), file_bytes.size(), "rb");
  check(file != nullptr);
  {
    CsvReader from_file(file, max_record_bytes);
    const std::vector<Record> file_records = read_all(from_file, bytes.size());
    check(file_records == memory_records);
  }
  std::fclose(file);
  return 0;
}
