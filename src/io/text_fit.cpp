// Which columns of a text table fit the terminal's width: the answer's before the echo of the
// input.

#include <algorithm>
#include <numeric>

#include "tmbs/io/table_writer.hpp"

namespace tmbs::io {

std::vector<std::size_t> text_columns_within(const std::vector<Column>& columns,
                                             const std::vector<std::size_t>& shown,
                                             const std::vector<std::size_t>& widths,
                                             std::size_t limit) {
  std::vector<std::size_t> kept(shown.size());
  std::iota(kept.begin(), kept.end(), std::size_t{0});
  if (limit == 0 || shown.empty()) {
    return kept;
  }
  // The columns' widths and the spaces between them [characters].
  std::size_t width = std::accumulate(widths.begin(), widths.end(), shown.size() - 1);
  const bool status_last = columns[shown.back()].name == "status";
  const std::size_t droppable = shown.size() - (status_last ? 1 : 0);
  const std::size_t fewest = status_last ? 2 : 1;
  for (const bool echo : {true, false}) {
    for (std::size_t k = droppable; k-- > 0 && width > limit && kept.size() > fewest;) {
      if (columns[shown[k]].text_echo == echo) {
        kept.erase(std::find(kept.begin(), kept.end(), k));
        width -= widths[k] + 1;
      }
    }
  }
  return kept;
}

}  // namespace tmbs::io
