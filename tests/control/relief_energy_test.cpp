// The hydraulic actuator's energy bookkeeping, written again here from the closed loop's state
// history (not from any energy function of the library): over generated sines and steps with
// the example hydraulics, driven hard enough that the relief valves open,
//
//   int sum_i PL_i Q_i dt = d(KE + PE) + d(E_oil) + int sum_i (Ctp PL_i^2 + PL_i Q_relief,i) dt
//
// the valves' hydraulic power into the load (PL the load pressure, Q the valve's flow by the
// signed square-root law) against the platform's kinetic and potential energy (1/2 w^T I w +
// 1/2 m v^2 + m g Z), the oil's compressed energy (Vt / (8 beta) PL^2 a leg, the energy whose
// rate is PL (Q - A L' - Ctp PL) under PL' = 4 beta / Vt (Q - A L' - Ctp PL)), the leakage's
// loss and the relief valves' (the flow they pass while a pressure is held at the relief). The
// load pressure never passes the relief pressure, and the pressure state (which the relief
// holds) passes it by no more than the integrator's tolerance.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "hydraulic_example.hpp"
#include "random_poses.hpp"
#include "tmbs/control/servo.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::sim {
namespace {

/// The powers and energies of one report, from its state alone (and L' = S [w; v]).
struct EnergyRow {
  double t = 0.0;
  double valve_power = 0.0;       // sum PL Q [in lb/s]
  double leakage_power = 0.0;     // sum Ctp PL^2
  std::array<double, 6> state{};  // the pressure states [psi]
  std::array<double, 6> rate{};   // 4 beta / Vt (Q - A L' - Ctp PL): the state's rate below
                                  // the relief [psi/s]
  std::array<double, 6> held{};   // PL (Q - A L' - Ctp PL) of each leg: the relief's power
                                  // while it holds the leg at the relief [in lb/s]
  double gross_power = 0.0;       // sum |PL Q|: the scale of the work
  double platform = 0.0;          // KE + PE [in lb]
  double oil = 0.0;               // sum Vt / (8 beta) PL^2 [in lb]
  double max_pressure = 0.0;      // max |PL| [psi]
  double max_state = 0.0;         // max |pressure state| [psi]
  bool relieving = false;         // some leg at the relief
};

EnergyRow energy_row(const ServoSample& s, const HydraulicParameters& h,
                     const MassProperties& mass) {
  EnergyRow row;
  row.t = s.time_s;
  const double relief = h.relief_pressure_psi.value_or(h.supply_pressure_psi);
  for (int i = 0; i < 6; ++i) {
    const double state = s.x(kServoActuatorOffset + i);
    const double pl = std::clamp(state, -relief, relief);
    const double spool = s.x(kServoSpoolOffset + i);
    // Q = Kv x sqrt(|Ps - sign(x) PL|) sign(Ps - sign(x) PL).
    const double sign = spool > 0.0 ? 1.0 : (spool < 0.0 ? -1.0 : 0.0);
    const double drop = h.supply_pressure_psi - sign * pl;
    const double q = h.valve_gain * spool * std::sqrt(std::abs(drop)) * (drop < 0.0 ? -1.0 : 1.0);
    const double leak = h.leakage_in3_per_s_psi * pl;
    const double net = q - h.piston_area_in2 * s.loop.length_rate(i) - leak;
    row.valve_power += pl * q;
    row.gross_power += std::abs(pl * q);
    row.leakage_power += pl * leak;
    row.state[static_cast<std::size_t>(i)] = state;
    row.held[static_cast<std::size_t>(i)] = pl * net;
    row.rate[static_cast<std::size_t>(i)] = 4.0 * h.bulk_modulus_psi / h.total_volume_in3 * net;
    row.relieving = row.relieving || std::abs(state) >= relief - 1e-3;
    row.oil += h.total_volume_in3 / (8.0 * h.bulk_modulus_psi) * pl * pl;
    row.max_pressure = std::max(row.max_pressure, std::abs(pl));
    row.max_state = std::max(row.max_state, std::abs(state));
  }
  const PlatformState& p = s.state;
  row.platform = 0.5 * p.w_BP_P.dot(mass.inertia_P.cwiseProduct(p.w_BP_P)) +
                 0.5 * mass.mass_dynamics * p.v_BPo_B.squaredNorm() +
                 mass.mass_dynamics * mass.gravity * p.pose.offset.z();
  return row;
}

/// The trapezoid's integral of a power over the rows, every `stride`-th row.
template <typename Power>
double integral(const std::vector<EnergyRow>& rows, std::size_t stride, Power power) {
  double sum = 0.0;
  for (std::size_t k = stride; k < rows.size(); k += stride) {
    sum += 0.5 * (power(rows[k - stride]) + power(rows[k])) * (rows[k].t - rows[k - stride].t);
  }
  return sum;
}

/// The relief valves' work: the integral of each leg's `held` power over the time its state is
/// at the relief (held there, PL does not move, so the whole net flow goes through the relief
/// valve). The power jumps where a leg reaches the relief and where it leaves it. Below the
/// relief the state moves at its rate 4 beta / Vt (Q - A L' - Ctp PL), at the relief it stands
/// still: the instant it arrives is the row before's state extrapolated along its rate, the
/// instant it leaves the row after's extrapolated back (errors O(h^2) in time), so that the
/// trapezoid keeps its order across the jump. A held state sits on the relief within the
/// integrator's error (below 1e-4 psi, either side): within kHeldBand of it a leg counts as
/// held. What that band could misplace is the oil's energy across it, Vt / (4 beta) PL
/// kHeldBand = 0.02 in lb a crossing for the example, against residuals of tens of in lb.
constexpr double kHeldBand = 1e-3;  // [psi]

double relief_work(const std::vector<EnergyRow>& rows, std::size_t stride, double relief_psi) {
  const double relief = relief_psi - kHeldBand;
  double sum = 0.0;
  for (std::size_t k = stride; k < rows.size(); k += stride) {
    const EnergyRow& a = rows[k - stride];
    const EnergyRow& b = rows[k];
    const double h = b.t - a.t;
    for (std::size_t i = 0; i < 6; ++i) {
      const double sa = std::abs(a.state[i]) - relief;
      const double sb = std::abs(b.state[i]) - relief;
      const bool in_a = sa >= 0.0;
      const bool in_b = sb >= 0.0;
      if (in_a && in_b) {
        sum += 0.5 * (a.held[i] + b.held[i]) * h;
      } else if (in_b) {  // arrives: a's state along a's rate reaches the relief at theta h
        const double theta = std::clamp(-sa / (std::abs(a.rate[i]) * h), 0.0, 1.0);
        const double at = a.held[i] + theta * (b.held[i] - a.held[i]);
        sum += 0.5 * (at + b.held[i]) * (1.0 - theta) * h;
      } else if (in_a) {  // leaves: b's state back along b's rate left the relief at theta h
        const double theta = std::clamp(1.0 + sb / (std::abs(b.rate[i]) * h), 0.0, 1.0);
        const double at = a.held[i] + theta * (b.held[i] - a.held[i]);
        sum += 0.5 * (a.held[i] + at) * theta * h;
      }
    }
  }
  return sum;
}

struct Balance {
  double work = 0.0;      // int valve power
  double stored = 0.0;    // d(KE + PE) + d(E_oil)
  double losses = 0.0;    // int leakage + relief
  double relief = 0.0;    // int relief
  double residual = 0.0;  // work - stored - losses
  double gross = 0.0;     // int |PL Q|
};

/// The balance over rows [0, last] with every `stride`-th row (last a multiple of stride).
Balance balance(const std::vector<EnergyRow>& rows, std::size_t stride, double relief) {
  Balance b;
  const std::size_t last = (rows.size() - 1) / stride * stride;
  const std::vector<EnergyRow> used(rows.begin(), rows.begin() + static_cast<long>(last) + 1);
  b.work = integral(used, stride, [](const EnergyRow& r) { return r.valve_power; });
  b.gross = integral(used, stride, [](const EnergyRow& r) { return r.gross_power; });
  b.relief = relief_work(used, stride, relief);
  b.losses = b.relief + integral(used, stride, [](const EnergyRow& r) { return r.leakage_power; });
  b.stored = (used.back().platform - used.front().platform) + (used.back().oil - used.front().oil);
  b.residual = b.work - b.stored - b.losses;
  return b;
}

TEST(ReliefEnergy, TheValvesWorkBalancesThePlatformTheOilAndTheLosses) {
  const Platform platform = default_platform();
  ServoParameters servo;
  servo.actuator = ActuatorType::kHydraulic;
  servo.hydraulic = testing::example_hydraulics(true);
  servo.natural_frequency_hz = 20.0;  // a stiff loop that asks the valves for everything
  const HydraulicParameters& h = servo.hydraulic;

  std::mt19937_64 generator(testing::test_seed());
  std::uniform_int_distribution<int> dof(0, 5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ServoCommand> commands;
  {
    ServoCommand harsh;  // the sine, which reaches the relief
    harsh.kind = ServoCommand::Kind::kSine;
    harsh.dof = 5;
    harsh.amplitude = 1.0;
    harsh.frequency_hz = 10.0;
    commands.push_back(harsh);
  }
  for (int k = 0; k < 4; ++k) {
    ServoCommand c;
    c.dof = dof(generator);
    c.amplitude = (c.dof < 3 ? 0.06 : 3.0) * (0.3 + 0.7 * unit(generator));
    if (k % 2 == 0) {
      c.kind = ServoCommand::Kind::kSine;
      c.frequency_hz = 2.0 + 8.0 * unit(generator);
    } else {
      c.kind = ServoCommand::Kind::kStep;
      c.amplitude *= unit(generator) < 0.5 ? 1.0 : -1.0;
    }
    commands.push_back(c);
  }

  int relieving_runs = 0;
  for (const ServoCommand& command : commands) {
    ServoOptions options;
    options.servo = servo;
    options.command = command;
    options.end_time_s = 0.4;
    options.communication_interval_s = 5e-5;
    options.full_report = false;
    std::vector<EnergyRow> rows;
    const SimulationResult result = run_servo(platform, options, [&](const ServoSample& s) {
      rows.push_back(energy_row(s, h, platform.mass));
    });
    const char* kind = command.kind == ServoCommand::Kind::kSine ? "sine" : "step";
    ASSERT_EQ(result.status, Status::kOk) << kind << " dof " << command.dof;

    double max_pressure = 0.0;
    double max_state = 0.0;
    bool relieving = false;
    for (const EnergyRow& r : rows) {
      max_pressure = std::max(max_pressure, r.max_pressure);
      max_state = std::max(max_state, r.max_state);
      relieving = relieving || r.relieving;
    }
    relieving_runs += relieving ? 1 : 0;
    const double relief = h.supply_pressure_psi;
    EXPECT_LE(max_pressure, relief);
    // The state the relief holds: at the relief its rate is only the one that lowers it, so it
    // passes it only by the integrator's error (rtol 1e-10 of a few thousand psi) and the
    // dense output's between steps.
    EXPECT_LE(max_state, relief * (1.0 + 1e-6));

    const Balance fine = balance(rows, 1, relief);
    const Balance coarse = balance(rows, 2, relief);  // every other row: the residual's trend
    std::printf(
        "%s dof %d amplitude %.4g f %.3g: work %.6g in lb, stored %.6g, losses %.6g (relief %.4g), "
        "residual %.3g (coarse %.3g), gross %.4g, max |PL| %.1f psi, max state %.6f psi\n",
        kind, command.dof, command.amplitude, command.frequency_hz, fine.work, fine.stored,
        fine.losses, fine.relief, fine.residual, coarse.residual, fine.gross, max_pressure,
        max_state);
    // The residual is the trapezoid's: at the relief's jumps and the kinks (the spool through
    // zero, where sqrt(Ps -+ PL) switches) it is first order in the interval, and it shrinks
    // with it (the harsh sine's -215, -103, -52, -13 in lb at 2e-4, 1e-4, 5e-5, 2.5e-5 s; the
    // integrator's rtol = atol = 1e-10 leaves about 1e-10 of the energies). 1e-4 of the gross
    // work is twice the largest seen at 5e-5 s, and it tells each term apart: without the
    // relief's term the residual is about its work (up to 0.9 of the gross), without the
    // leakage's about 1e-2 of it.
    EXPECT_LE(std::abs(fine.residual), 1e-4 * fine.gross) << kind << " dof " << command.dof;
    // The relief valves dissipate.
    EXPECT_GE(fine.relief, -1e-6 * fine.gross) << kind << " dof " << command.dof;
  }
  EXPECT_GE(relieving_runs, 1) << "some run reaches the relief pressure";
}

}  // namespace
}  // namespace tmbs::sim
