// run_rows_ahead: the row engine for commands whose rows are solved a block at a time, the
// block before written on another thread meanwhile (tmbs pose).

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "row_engine_parts.hpp"
#include "tmbs/cli/row_engine.hpp"

namespace tmbs::cli {
namespace {

using Status = io::BatchInput::Status;

/// Input rows read ahead of their output: each row's status, line, passed-through fields,
/// what failed upstream and values, and the values of the rows that have them, for `solve`.
struct RowBlock {
  std::size_t rows = 0;
  std::vector<Status> status;
  std::vector<std::size_t> line;
  std::vector<std::string> passthrough;  // rows x passed-through fields
  std::vector<std::string> upstream_error;
  std::vector<Vector6d> values;  // rows x groups (unused on rows failed upstream)
  std::vector<Vector6d> solve_values;
};

/// The passed-through text (and messages of rows failed upstream) a block holds before it ends
/// short of kRowsAheadBlock rows: lines of up to 1 MiB must not make a block of a gigabyte.
constexpr std::size_t kBlockTextBytes = std::size_t{1} << 22;

/// `text` into `kept`, whose storage is given back where it is far beyond the text's (a long
/// field in one block must not keep its room in every block after it).
void keep_text(std::string& kept, std::string_view text) {
  kept.assign(text.data(), text.size());
  if (kept.capacity() > 4 * kept.size() + 4096) {
    kept.shrink_to_fit();
  }
}

/// Reads up to kRowsAheadBlock rows, or rows with kBlockTextBytes of text, into `block` (its
/// strings keep their storage from block to block): kRow when it is full and more may follow,
/// else the status that ended it (kEnd, kError).
Status read_block(io::BatchInput& input, std::size_t passthrough_count, std::size_t groups,
                  std::vector<Vector6d>& values, RowBlock& block) {
  block.rows = 0;
  block.solve_values.clear();
  std::size_t text_bytes = 0;
  while (block.rows < kRowsAheadBlock) {
    if (text_bytes >= kBlockTextBytes) {
      return Status::kRow;
    }
    const Status status = input.next(values);
    if (status == Status::kEnd || status == Status::kError) {
      return status;
    }
    const std::size_t r = block.rows++;
    if (block.status.size() < block.rows) {
      block.status.resize(block.rows);
      block.line.resize(block.rows);
      block.upstream_error.resize(block.rows);
      block.passthrough.resize(block.rows * passthrough_count);
      block.values.resize(block.rows * groups);
    }
    block.status[r] = status;
    block.line[r] = input.line();
    const std::span<const std::string_view> fields = input.passthrough();
    for (std::size_t p = 0; p < passthrough_count; ++p) {
      const std::string_view field = p < fields.size() ? fields[p] : std::string_view();
      keep_text(block.passthrough[r * passthrough_count + p], field);
      text_bytes += field.size();
    }
    if (status == Status::kFailedRow) {
      keep_text(block.upstream_error[r], input.error());
      text_bytes += input.error().size();
      continue;
    }
    for (std::size_t g = 0; g < groups; ++g) {
      block.values[r * groups + g] = values[g];
      block.solve_values.push_back(values[g]);
    }
  }
  return Status::kRow;
}

/// Writes the rows of a solved block; the exit status where the run stops.
std::optional<int> write_block(std::string_view command, detail::RowOutput& out,
                               const RowBlock& block, std::size_t groups, const RowFunction& row,
                               std::vector<Cell>& cells, std::vector<std::string_view>& fields) {
  const std::size_t passthrough_count = out.passthrough_count;
  for (std::size_t r = 0; r < block.rows; ++r) {
    ++out.rows;
    for (std::size_t p = 0; p < passthrough_count; ++p) {
      fields[p] = block.passthrough[r * passthrough_count + p];
    }
    const detail::RowSource source{fields, block.upstream_error[r], block.status[r], block.line[r]};
    if (const std::optional<int> stop =
            detail::emit_row(command, out, source, row,
                             std::span(block.values).subspan(r * groups, groups), cells)) {
      return stop;
    }
  }
  return std::nullopt;
}

}  // namespace

int run_rows_ahead(std::string_view command, const CommonOptions& options,
                   std::span<const InputGroup> groups, std::vector<Column> result_columns,
                   const RowsAhead& ahead, const RowFunction& row,
                   const TextBlockFunction& text_block) {
  detail::RowOutput out;
  if (const std::optional<int> failed =
          detail::open_rows(command, options, groups, std::move(result_columns), text_block, out)) {
    return *failed;
  }
  io::BatchInput& input = *out.input;
  const std::size_t group_count = groups.size();
  std::array<RowBlock, kRowsAheadSlots> blocks;
  std::vector<Vector6d> values(group_count);
  std::vector<Cell> cells(out.column_count);
  std::vector<std::string_view> fields(out.passthrough_count);
  // Each block is solved while, on another thread, the block before it is written, and the
  // next is read into a third slot (on whichever thread `ahead.solve` finds is to finish
  // first); the last block's rows are written after its solve.
  const std::size_t none = kRowsAheadSlots;
  std::size_t waiting = none;  // the slot of a solved block not yet written
  std::size_t current = 0;
  Status last = read_block(input, out.passthrough_count, group_count, values, blocks[current]);
  for (;;) {
    RowBlock& block = blocks[current];
    const std::size_t next = (current + 1) % kRowsAheadSlots;
    const bool read_next = last == Status::kRow;
    std::optional<int> stop;
    Status next_last = Status::kEnd;
    const std::function<void()> write_waiting = [&] {
      ahead.begin(static_cast<int>(waiting));
      stop = write_block(command, out, blocks[waiting], group_count, row, cells, fields);
    };
    const std::function<void()> read_ahead = [&] {
      next_last = read_block(input, out.passthrough_count, group_count, values, blocks[next]);
    };
    const std::function<void()> nothing;
    if (block.rows > 0) {
      ahead.solve(static_cast<int>(current), block.solve_values,
                  waiting != none ? write_waiting : nothing, read_next ? read_ahead : nothing);
    } else if (waiting != none) {
      write_waiting();
    }
    if (stop) {
      return *stop;
    }
    waiting = block.rows > 0 ? current : none;
    if (!read_next) {
      if (waiting != none) {
        write_waiting();  // the last block
        if (stop) {
          return *stop;
        }
      }
      return last == Status::kError ? detail::input_failed(command, out)
                                    : detail::finish_rows(command, out);
    }
    current = next;
    last = next_last;
  }
}

}  // namespace tmbs::cli
