#pragma once
/// \file
/// The columns of `tmbs simulate` and `tmbs hold` (the quantities of the report's Figure 5-5)
/// and the cells of one report.

#include <vector>

#include "tmbs/io/table_writer.hpp"
#include "tmbs/motion/dynamics.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::app {

/// The columns of a simulation report: T, L1..L6, DL1..DL6, LD1..LD6, EUx..EUz, EUxD..EUzD,
/// X Y Z, VX VY VZ, AX AY AZ, WX WY WZ, WDX WDY WDZ, WXB WYB WZB, WDXB WDYB WDZB, E0..E3,
/// QUAT0..QUAT3, and with the D matrix D_STATUS, D11..D66.
std::vector<io::Column> simulate_columns(bool with_decoupling);

/// Fills `cells` (resized to the column count once, then reused) with one report.
void simulate_cells(const sim::Sample& sample, bool with_decoupling, std::vector<io::Cell>& cells);

/// The columns of `tmbs hold`: Q1..Q6, L1..L6, DL1..DL6.
std::vector<io::Column> hold_columns();

/// The cells of `tmbs hold`.
std::vector<io::Cell> hold_cells(const HoldForces& hold);

}  // namespace tmbs::app
