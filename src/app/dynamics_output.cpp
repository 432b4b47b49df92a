#include "tmbs/app/dynamics_output.hpp"

#include <string>

#include <fmt/format.h>

namespace tmbs::app {
namespace {

void add_numbered(std::vector<io::Column>& columns, const char* prefix, int count, const char* unit,
                  int decimals) {
  for (int i = 1; i <= count; ++i) {
    columns.push_back({fmt::format("{}{}", prefix, i), unit, decimals});
  }
}

void add_named(std::vector<io::Column>& columns, std::initializer_list<const char*> names,
               const char* unit, int decimals) {
  for (const char* name : names) {
    columns.push_back({name, unit, decimals});
  }
}

template <typename Vector>
void push(std::vector<io::Cell>& cells, std::size_t& k, const Vector& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    cells[k++] = values(i);
  }
}

}  // namespace

std::vector<io::Column> simulate_columns(bool with_decoupling) {
  std::vector<io::Column> columns;
  columns.push_back({"T", "s", 4});
  add_numbered(columns, "L", 6, "in", 4);
  add_numbered(columns, "DL", 6, "in", 4);
  add_numbered(columns, "LD", 6, "in/s", 4);
  add_named(columns, {"EUx", "EUy", "EUz"}, "rad", 6);
  add_named(columns, {"EUxD", "EUyD", "EUzD"}, "rad/s", 6);
  add_named(columns, {"X", "Y", "Z"}, "in", 4);
  add_named(columns, {"VX", "VY", "VZ"}, "in/s", 4);
  add_named(columns, {"AX", "AY", "AZ"}, "in/s^2", 4);
  add_named(columns, {"WX", "WY", "WZ"}, "rad/s", 6);
  add_named(columns, {"WDX", "WDY", "WDZ"}, "rad/s^2", 6);
  add_named(columns, {"WXB", "WYB", "WZB"}, "rad/s", 6);
  add_named(columns, {"WDXB", "WDYB", "WDZB"}, "rad/s^2", 6);
  add_named(columns, {"E0", "E1", "E2", "E3"}, "", 6);
  add_named(columns, {"QUAT0", "QUAT1", "QUAT2", "QUAT3"}, "", 6);
  if (with_decoupling) {
    columns.push_back({"D_STATUS", "", 0});
    for (int row = 1; row <= 6; ++row) {
      for (int col = 1; col <= 6; ++col) {
        columns.push_back({fmt::format("D{}{}", row, col), "lb s^2/in", 3});
      }
    }
  }
  return columns;
}

void simulate_cells(const sim::Sample& sample, bool with_decoupling, std::vector<io::Cell>& cells) {
  // T; L, DL, LD; EU, EUD; X, V, A; W, WD, WB, WDB; E, QUAT; D_STATUS and D.
  const std::size_t count = 1 + 18 + 6 + 9 + 12 + 8 + (with_decoupling ? 37 : 0);
  if (cells.size() != count) {
    cells.resize(count);
  }
  const DynamicsReport& report = sample.report;
  std::size_t k = 0;
  cells[k++] = sample.time_s;
  push(cells, k, report.actuators.length);
  push(cells, k, report.actuators.leg_command);
  push(cells, k, report.length_rate);
  push(cells, k, report.euler);
  push(cells, k, report.euler_rate);
  push(cells, k, report.offset);
  push(cells, k, report.v_BPo_B);
  push(cells, k, report.a_BPo_B);
  push(cells, k, report.w_BP_P);
  push(cells, k, report.wd_BP_P);
  push(cells, k, report.w_BP_B);
  push(cells, k, report.wd_BP_B);
  push(cells, k, report.euler_magnitude);
  push(cells, k, report.quaternion);
  if (with_decoupling) {
    // Unavailable where S is singular: the status says so and the entries are NaN (null in
    // JSON), never numbers from a meaningless inverse.
    cells[k++] = std::string_view(report.decoupling_status == Status::kOk ? "ok" : "singular");
    for (int row = 0; row < 6; ++row) {
      for (int col = 0; col < 6; ++col) {
        cells[k++] = report.D(row, col);
      }
    }
  }
}

std::vector<io::Column> hold_columns() {
  std::vector<io::Column> columns;
  add_numbered(columns, "Q", 6, "lb", 4);
  add_numbered(columns, "L", 6, "in", 4);
  add_numbered(columns, "DL", 6, "in", 4);
  return columns;
}

std::vector<io::Cell> hold_cells(const HoldForces& hold) {
  std::vector<io::Cell> cells(18);
  std::size_t k = 0;
  push(cells, k, hold.force_lb);
  push(cells, k, hold.actuators.length);
  push(cells, k, hold.actuators.leg_command);
  return cells;
}

}  // namespace tmbs::app
