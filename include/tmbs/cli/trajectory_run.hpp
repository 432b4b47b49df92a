#pragma once
/// \file
/// `tmbs trajectory`: reads the samples of a motion, derives the rates and accelerations the
/// input does not give, solves the inverse dynamics of each row, checks the limits and writes
/// the rows (or the summary) and the plot.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tmbs/app/trajectory_engine.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/limits.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::cli {

/// The options of `tmbs trajectory`.
struct TrajectoryArguments {
  app::TrajectorySettings settings;  // the limits' numbers, --smooth and the flags
  std::string input;
  std::string format = "auto";
  std::string columns;  // --columns (choose_columns)
  std::string stroke;   // --stroke MIN,MAX
  std::string force;    // --force MIN,MAX
  bool summary = false;
  bool degrees = false;  // --degrees: the pose's angles (and WX.., WDX..) in degrees
  std::string plot;
};

/// The table's format, and with --summary the columns of its table shown (choose_columns;
/// those of the rows are chosen once the input's header is read).
struct TableChoice {
  io::OutputFormat format = io::OutputFormat::kCsv;
  std::vector<std::size_t> summary_columns;
};

/// Runs the command on the input of `arguments` with the limits given; the exit status.
int run_trajectory(const TrajectoryArguments& arguments, const Platform& platform,
                   const ActuatorLimits& limits, const TableChoice& table);

}  // namespace tmbs::cli
