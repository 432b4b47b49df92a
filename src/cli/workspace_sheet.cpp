// tmbs workspace's data sheet at a pose: the excursion of each degree of freedom, the speeds
// and the pure wrenches, as table rows and as text.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/units.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/workspace_report.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::cli {
namespace {

using app::kDofNames;
using app::kDofWords;
using app::limit_text;
using io::Cell;
using io::Column;

}  // namespace

/// The rows of the table (CSV, JSON, or text with --columns): one per degree of freedom, then
/// the payload.
void write_sheet_table(const Sheet& sheet, io::OutputFormat format,
                       std::vector<std::size_t> shown) {
  io::TableWriter writer(stdout, format, sheet_columns(), std::move(shown));
  sheet_rows(sheet, [&writer](const std::vector<Cell>& cells) { writer.write_row(cells); });
  writer.finish();
}

namespace {

/// Rows of cells as text, each column padded to its widest cell.
void append_aligned(std::string& text, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) {
      widths[c] = std::max(widths[c], row[c].size());
    }
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) {
        line.append(widths[c] - row[c].size() + 2, ' ');
      }
    }
    text += line;
    text += '\n';
  }
}

/// The sheet's first lines: the pose and the limits.
void append_sheet_head(std::string& text, const Sheet& sheet) {
  auto out = std::back_inserter(text);
  const Vector6d q = sheet.pose.to_vector();
  fmt::format_to(out,
                 "Motion base data sheet at the pose EUx {:.3f}, EUy {:.3f}, EUz {:.3f} deg, "
                 "X {:.3f}, Y {:.3f}, Z {:.3f} in\n",
                 q(0) * app::kDegPerRad, q(1) * app::kDegPerRad, q(2) * app::kDegPerRad, q(3), q(4),
                 q(5));
  text += "Limits:";
  if (sheet.limits.stroke) {
    fmt::format_to(out, " stroke {:.2f} .. {:.2f} in ({:.4f} .. {:.4f} m);",
                   sheet.limits.stroke->min_length, sheet.limits.stroke->max_length,
                   sheet.limits.stroke->min_length * app::kMetrePerInch,
                   sheet.limits.stroke->max_length * app::kMetrePerInch);
  }
  if (sheet.limits.max_speed) {
    fmt::format_to(out, " actuator speed {:.2f} in/s ({:.4f} m/s);", *sheet.limits.max_speed,
                   *sheet.limits.max_speed * app::kMetrePerInch);
  }
  if (sheet.limits.force) {
    fmt::format_to(out, " actuator force {:.0f} .. {:.0f} lb ({:.2f} .. {:.2f} kN);",
                   sheet.limits.force->min_force, sheet.limits.force->max_force,
                   sheet.limits.force->min_force * app::kNewtonPerPound / 1000.0,
                   sheet.limits.force->max_force * app::kNewtonPerPound / 1000.0);
  }
  text.back() = '\n';
  text += '\n';
}

/// The cells of degree of freedom k: its excursions and what stops them, its speed, its
/// largest pure torque or force with the weight held and without it.
std::vector<std::string> dof_row(const Sheet& sheet, int k) {
  const auto index = static_cast<std::size_t>(k);
  const bool angle = k < 3;
  std::vector<std::string> row;
  row.push_back(fmt::format("{} {}", kDofWords[index], kDofNames[index]));
  if (sheet.excursion) {
    const Excursion& e = sheet.excursion->dof[index];
    for (const auto& [value, hit] :
         {std::pair{e.min, e.min_limit}, std::pair{e.max, e.max_limit}}) {
      row.push_back(angle ? fmt::format("{:+.3f} deg", value * app::kDegPerRad)
                          : fmt::format("{:+.3f} in", value));
      row.push_back(angle ? fmt::format("{:+.5f} rad", value)
                          : fmt::format("{:+.4f} m", value * app::kMetrePerInch));
      row.push_back(limit_text(hit));
    }
  } else {
    row.insert(row.end(), {"-", "", "", "-", "", ""});
  }
  if (sheet.speed) {
    const double v = sheet.speed->speed(k);
    row.push_back(angle ? fmt::format("{:.2f} deg/s", v * app::kDegPerRad)
                        : fmt::format("{:.2f} in/s", v));
    row.push_back(angle ? fmt::format("{:.4f} rad/s", v)
                        : fmt::format("{:.4f} m/s", v * app::kMetrePerInch));
  } else {
    row.insert(row.end(), {"-", ""});
  }
  if (sheet.wrench && sheet.wrench->status == Status::kOk) {
    const double lo = sheet.wrench->held_min(k);
    const double hi = sheet.wrench->held_max(k);
    if (std::isfinite(lo) && std::isfinite(hi)) {
      row.push_back(angle ? fmt::format("{:.0f} .. {:.0f} in lb", lo, hi)
                          : fmt::format("{:.0f} .. {:.0f} lb", lo, hi));
      row.push_back(angle ? fmt::format("{:.1f} .. {:.1f} kN m",
                                        lo * app::kNewtonMetrePerInchPound / 1000.0,
                                        hi * app::kNewtonMetrePerInchPound / 1000.0)
                          : fmt::format("{:.1f} .. {:.1f} kN", lo * app::kNewtonPerPound / 1000.0,
                                        hi * app::kNewtonPerPound / 1000.0));
    } else {
      row.insert(row.end(), {"cannot hold the weight", ""});
    }
    const double free_lo = sheet.wrench->min(k);
    const double free_hi = sheet.wrench->max(k);
    row.push_back(angle ? fmt::format("{:.0f} .. {:.0f} in lb", free_lo, free_hi)
                        : fmt::format("{:.0f} .. {:.0f} lb", free_lo, free_hi));
  } else {
    row.push_back(sheet.wrench ? "singular wrench map" : "-");
  }
  return row;
}

/// The payload held at rest (when the wrench map is regular) and what the sheet's numbers mean.
void append_sheet_foot(std::string& text, const Sheet& sheet) {
  auto out = std::back_inserter(text);
  if (sheet.wrench && sheet.wrench->status == Status::kOk) {
    const double payload = sheet.wrench->payload_lb;
    if (const std::string status = payload_status(sheet); status != "ok") {
      fmt::format_to(out, "\nPayload held at rest: none: {}.\n", status.substr(12));
    } else {
      fmt::format_to(out,
                     "\nPayload held at rest: {:.0f} lb ({:.2f} kN) beyond the platform's own "
                     "{:.0f} lb ({}).\n",
                     payload, payload * app::kNewtonPerPound / 1000.0, sheet.weight_lb,
                     limit_text(sheet.wrench->payload_limit));
    }
  }
  text +=
      "\nEach degree of freedom alone from the pose: excursions to 1e-9 rad or in with the "
      "actuator and\nbound that stops them; speeds with every |LD_i| within the actuator speed "
      "(angular rates\nabout the platform's axes); the largest pure torque or force within the "
      "actuator forces,\nwith the platform's weight held and without it (about zero force; a "
      "positive actuator force\npushes, the actuator extending against the load).\n";
}

}  // namespace

void print_sheet(std::string& text, const Sheet& sheet) {
  append_sheet_head(text, sheet);
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"degree", "excursion -", "(SI)", "stopped by", "excursion +", "(SI)",
                  "stopped by", "speed", "(SI)", "force/torque, weight held", "(SI)",
                  "without the weight"});
  for (int k = 0; k < 6; ++k) {
    rows.push_back(dof_row(sheet, k));
  }
  append_aligned(text, rows);
  append_sheet_foot(text, sheet);
}

}  // namespace tmbs::cli
