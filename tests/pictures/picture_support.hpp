#pragma once
// The picture tests' tools: a stand-in gnuplot that keeps the script it is handed and runs the
// real one, the datablocks of a script, and the line segments of an SVG by colour.

#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "run_tmbs.hpp"
#include "text_scan.hpp"
#include "tmbs/cli/gnuplot.hpp"

namespace tmbs::pictures::testing {

using namespace tmbs::testing;  // NOLINT: run_tmbs, scratch files

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos;
       at = text.find(part, at + part.size())) {
    ++count;
  }
  return count;
}

inline bool have_gnuplot() { return !tmbs::cli::find_on_path("gnuplot").empty(); }

/// A folder holding a stand-in `gnuplot` that copies its script to `kept`, then runs `body`
/// (by default the real gnuplot on the script); the folder, to put first on PATH.
inline std::string stand_in_gnuplot(const std::string& name, const std::string& kept,
                                    std::string body = "") {
  const std::string folder = scratch_dir() + "/" + name;
  EXPECT_EQ(std::system(("mkdir -p '" + folder + "'").c_str()), 0);
  if (body.empty()) {
    body = "exec '" + tmbs::cli::find_on_path("gnuplot") + "' \"$1\"\n";
  }
  write_file(name + "/gnuplot", "#!/bin/sh\ncp \"$1\" '" + kept + "'\n" + body);
  EXPECT_EQ(std::system(("chmod +x '" + folder + "/gnuplot'").c_str()), 0);
  return folder;
}

/// Runs `tmbs <arguments>` with the stand-in first on PATH.
inline RunResult run_with(const std::string& folder, const std::string& arguments) {
  return run_shell("PATH='" + folder + "':\"$PATH\" {tmbs} " + arguments);
}

/// The datablocks of a script in order: name and the lines between `$name << EOD` and `EOD`.
struct Datablock {
  std::string name;
  std::vector<std::string> lines;
};
inline std::vector<Datablock> datablocks(const std::string& script) {
  std::vector<Datablock> blocks;
  std::size_t at = 0;
  bool inside = false;
  while (at < script.size()) {
    std::size_t end = script.find('\n', at);
    if (end == std::string::npos) {
      end = script.size();
    }
    const std::string line = script.substr(at, end - at);
    at = end + 1;
    if (inside) {
      if (line == "EOD") {
        inside = false;
      } else {
        blocks.back().lines.push_back(line);
      }
    } else if (line.size() > 8 && line[0] == '$' && line.ends_with(" << EOD")) {
      blocks.push_back({line.substr(1, line.size() - 8), {}});
      inside = true;
    }
  }
  return blocks;
}

/// Whether splot would read a block as a mesh: a single blank line between two data lines
/// (two blank lines start a new data set, which splot does not join).
inline bool makes_a_mesh(const Datablock& block) {
  for (std::size_t k = 1; k + 1 < block.lines.size(); ++k) {
    if (block.lines[k].empty() && !block.lines[k - 1].empty() && !block.lines[k + 1].empty()) {
      return true;
    }
  }
  return false;
}

/// The data sets of a block (runs of data lines between double blank lines), each its lines.
inline std::vector<std::vector<std::string>> data_sets(const Datablock& block) {
  std::vector<std::vector<std::string>> sets(1);
  for (const std::string& line : block.lines) {
    if (line.empty()) {
      if (!sets.back().empty()) {
        sets.emplace_back();
      }
    } else {
      sets.back().push_back(line);
    }
  }
  if (sets.back().empty()) {
    sets.pop_back();
  }
  return sets;
}

/// An SVG's polylines: the stroke colour ("rgb(  0,   0,   0)", "black", ...) and the points
/// of each subpath (M x,y L x,y ...).
struct SvgPolyline {
  std::string stroke;
  std::vector<Eigen::Vector2d> points;
};
inline std::vector<SvgPolyline> svg_polylines(const std::string& svg) {
  std::vector<SvgPolyline> lines;
  // Each <path stroke='...' ... d='...'>, and in d each "M x,y" or "L x,y".
  std::size_t from = 0;
  while (auto stroke = text_between(svg, "<path stroke='", "'", from, &from)) {
    const std::size_t tag_end = svg.find('>', from);
    const std::size_t d_at = svg.find(" d='", from);
    if (d_at == std::string::npos || d_at > tag_end) {
      continue;
    }
    const std::optional<std::string> d = text_between(svg, " d='", "'", d_at, &from);
    if (!d) {
      break;
    }
    const char* at = d->c_str();
    const char* const end = at + d->size();
    while (at < end) {
      const char command = *at++;
      if (command != 'M' && command != 'L') {
        continue;
      }
      char* after_x = nullptr;
      const double x = std::strtod(at, &after_x);
      if (after_x == at || *after_x != ',') {
        continue;
      }
      char* after_y = nullptr;
      const double y = std::strtod(after_x + 1, &after_y);
      if (after_y == after_x + 1) {
        continue;
      }
      at = after_y;
      if (command == 'M') {
        lines.push_back({*stroke, {}});
      }
      if (!lines.empty()) {
        lines.back().points.emplace_back(x, y);
      }
    }
  }
  return lines;
}

/// The position of each text of the SVG (its translate()), by its content: each
/// <g transform="translate(x,y)" ...> followed by <text>, and its first run of characters
/// (inside a <tspan> when there is one).
inline std::multimap<std::string, Eigen::Vector2d> svg_texts(const std::string& svg) {
  std::multimap<std::string, Eigen::Vector2d> texts;
  std::size_t from = 0;
  while (auto position = text_between(svg, "<g transform=\"translate(", ")\"", from, &from)) {
    const std::size_t comma = position->find(',');
    const std::optional<double> x = whole_number(position->substr(0, comma));
    const std::optional<double> y =
        comma == std::string::npos ? std::nullopt : whole_number(position->substr(comma + 1));
    const std::size_t tag_end = svg.find('>', from);
    if (!x || !y || tag_end == std::string::npos) {
      continue;
    }
    std::size_t at = tag_end + 1;
    while (at < svg.size() && std::isspace(static_cast<unsigned char>(svg[at])) != 0) {
      ++at;
    }
    if (svg.compare(at, 6, "<text>") != 0) {
      continue;
    }
    at += 6;
    if (svg.compare(at, 6, "<tspan") == 0) {
      const std::size_t tspan_end = svg.find('>', at);
      if (tspan_end == std::string::npos) {
        continue;
      }
      at = tspan_end + 1;
    }
    const std::size_t text_end = svg.find('<', at);
    if (text_end == std::string::npos) {
      continue;
    }
    texts.emplace(svg.substr(at, text_end - at), Eigen::Vector2d(*x, *y));
  }
  return texts;
}

}  // namespace tmbs::pictures::testing
