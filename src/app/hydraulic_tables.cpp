// The tables of the oil columns: the modes with the valves blocked and the largest sines.

#include "tmbs/app/hydraulic_tables.hpp"

#include <array>
#include <string_view>

#include <fmt/format.h>

#include "tmbs/app/hydraulic_envelope.hpp"
#include "tmbs/app/length_limits.hpp"

namespace tmbs::app {

namespace {

/// The shares of a mode's energy, one per coordinate (rotations about the platform's axes,
/// translations along the base's), named as the pose's coordinates.
constexpr std::array<std::string_view, 6> kShareNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

}  // namespace

std::vector<io::Column> oil_mode_columns() {
  std::vector<io::Column> columns;
  for (int j = 1; j <= 6; ++j) {
    columns.push_back({fmt::format("f{}", j), "Hz", 4});
  }
  for (int j = 1; j <= 6; ++j) {
    for (const std::string_view name : kShareNames) {
      columns.push_back({fmt::format("M{}_{}", j, name), "", 4});
    }
  }
  for (const char* prefix : {"XP", "V1_", "V2_", "KOIL"}) {
    const bool piston = prefix[0] == 'X';
    const bool stiffness = prefix[0] == 'K';
    for (int i = 1; i <= kActuatorCount; ++i) {
      columns.push_back({fmt::format("{}{}", prefix, i),
                         piston ? "in" : (stiffness ? "lb/in" : "in^3"), piston ? 4 : 1});
    }
  }
  return columns;
}

void oil_mode_cells(const OilColumnModes& modes, std::vector<io::Cell>& cells) {
  cells.clear();
  const auto put = [&cells](const auto& vector) {
    for (Eigen::Index k = 0; k < vector.size(); ++k) {
      cells.emplace_back(vector(k));
    }
  };
  put(modes.frequency_hz);
  for (int j = 0; j < 6; ++j) {
    put(modes.energy_share.col(j));
  }
  put(modes.legs.piston_in);
  put(modes.legs.volume_a_in3);
  put(modes.legs.volume_b_in3);
  put(modes.legs.k_leg_lb_per_in);
}

std::string oil_modes_failure(const OilColumnModes& modes) {
  if (modes.status == Status::kOutsideStroke) {
    for (int i = 0; i < kActuatorCount; ++i) {
      const bool empty_a = !(modes.legs.volume_a_in3(i) > 0.0);
      if (empty_a || !(modes.legs.volume_b_in3(i) > 0.0)) {
        return fmt::format(
            "end of stroke: leg {}'s chamber {} has volume {:.6g} in^3 (L{} - L_mid = {:.6g} in; "
            "no oil column)",
            i + 1, empty_a ? "V1" : "V2",
            empty_a ? modes.legs.volume_a_in3(i) : modes.legs.volume_b_in3(i), i + 1,
            modes.legs.piston_in(i));
      }
    }
  }
  if (modes.status == Status::kSingularMatrix) {
    return "S is singular: the oil columns do not hold the platform (no modes)";
  }
  if (modes.status == Status::kNonFinite && !modes.length_in.allFinite()) {
    return std::string(kLengthsNotFinite);
  }
  return fmt::format("no modes: {}", describe(modes.status));
}

std::vector<io::Column> sine_limit_columns() {
  std::vector<io::Column> columns = {{"frequency", "Hz", 4}};
  for (std::size_t d = 0; d < 6; ++d) {
    const char* unit = d < 3 ? "rad" : "in";
    const int decimals = d < 3 ? 6 : 4;
    for (const char* prefix : {"AMP_", "STROKE_", "FLOW_", "FORCE_"}) {
      columns.push_back({fmt::format("{}{}", prefix, kShareNames[d]), unit, decimals});
    }
    columns.push_back({fmt::format("LIMIT_{}", kShareNames[d]), "", 0});
  }
  return columns;
}

void sine_limit_cells(const SineEnvelope& envelope, double frequency_hz,
                      std::vector<io::Cell>& cells) {
  cells.assign({frequency_hz});
  const bool ok = envelope.status == Status::kOk;
  for (std::size_t d = 0; d < 6; ++d) {
    const auto j = static_cast<Eigen::Index>(d);
    cells.emplace_back(envelope.amplitude(j));
    cells.emplace_back(envelope.stroke_amplitude(j));
    cells.emplace_back(envelope.flow_amplitude(j));
    cells.emplace_back(envelope.force_amplitude(j));
    cells.emplace_back(ok ? limit_word(envelope.limit[d]) : std::string_view("-"));
  }
}

std::string sine_limits_failure(const SineEnvelope& envelope) {
  return envelope.status == Status::kOutsideStroke
             ? std::string("end of stroke: a leg has no excursion left at the pose")
             : fmt::format("no envelope: {}", describe(envelope.status));
}

}  // namespace tmbs::app
