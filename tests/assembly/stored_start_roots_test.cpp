// The stored generic roots of the report's TMBS (src/core/assembly/assembly_stored_roots.cpp) are
// the roots build_start_system computes, bit for bit, in the same order, so that a run that takes
// them gives the same assembly modes as one that computes them; and they are taken for that
// geometry and seed only.

#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "assembly/assembly_homotopy.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs {
namespace {

using System = AssemblySolver::StartSystem;
using detail::Vector7c;

/// The system of `geometry` with its roots stored where known, or computed.
System start_system(const Geometry& geometry, std::uint64_t seed, detail::StartRoots roots) {
  System system;
  system.geometry = geometry;
  detail::build_start_system(system, seed, roots);
  return system;
}

/// The rows of the stored table for these roots, in hexadecimal floating point (exact).
std::string table_of(const System& system, const std::string& count_name = "kStoredRootCount") {
  std::string text = "constexpr int " + count_name + " = " + std::to_string(system.count) + ";\n";
  for (int k = 0; k < system.count; ++k) {
    text += "    {";
    for (int c = 0; c < 7; ++c) {
      const auto& y = system.roots[static_cast<std::size_t>(k)];
      char cell[80];
      std::snprintf(cell, sizeof cell, "%s%a, %a", c == 0 ? "" : ", ", y(c).real(), y(c).imag());
      text += cell;
    }
    text += "},\n";
  }
  return text;
}

TEST(StoredStartRoots, AreTheRootsTheTmbsSystemComputesBitForBit) {
  const System computed =
      start_system(tmbs_geometry(), kAssemblySeed, detail::StartRoots::kComputed);
  ASSERT_TRUE(computed.ready);
  ASSERT_EQ(computed.count, 28);  // the TMBS with its symmetric joints (a general 6-6 has 40)
  System stored = computed;       // the same chart and start parameters, its roots cleared
  stored.count = 0;
  stored.roots = {};
  ASSERT_TRUE(detail::stored_start_roots(stored, kAssemblySeed))
      << "no stored roots, or a stored root does not solve the system; the table is:\n"
      << table_of(computed);
  ASSERT_EQ(stored.count, computed.count) << table_of(computed);
  for (int k = 0; k < computed.count; ++k) {
    for (int c = 0; c < 7; ++c) {
      // Bit for bit: == on doubles, since any difference would change the tracked paths' last
      // digits and so the printed modes.
      const auto index = static_cast<std::size_t>(k);
      ASSERT_EQ(stored.roots[index](c), computed.roots[index](c))
          << "root " << k << ", coordinate " << c << "; the table is:\n"
          << table_of(computed);
    }
  }
  // The whole system built with the stored roots is the computed one: mirror pairs too.
  const System built =
      start_system(tmbs_geometry(), kAssemblySeed, detail::StartRoots::kStoredWhereKnown);
  EXPECT_EQ(built.ready, computed.ready);
  EXPECT_EQ(built.symmetric, computed.symmetric);
  EXPECT_EQ(built.mirror, computed.mirror);
  EXPECT_EQ(built.count, computed.count);
}

TEST(StoredStartRoots, AreTakenForTheTmbsAndTheDefaultSeedOnly) {
  System other_seed =
      start_system(tmbs_geometry(), kAssemblySeed + 1, detail::StartRoots::kComputed);
  EXPECT_FALSE(detail::stored_start_roots(other_seed, kAssemblySeed + 1));
  // A platform a hundredth of an inch higher: another geometry, whose roots are computed.
  Geometry higher = tmbs_geometry();
  higher.hgt += 0.01;
  System other_geometry = start_system(higher, kAssemblySeed, detail::StartRoots::kComputed);
  EXPECT_FALSE(detail::stored_start_roots(other_geometry, kAssemblySeed));
  EXPECT_TRUE(other_geometry.ready);
  // With the TMBS's joints but the chart of another seed, the stored roots solve nothing: even
  // when asked for the default seed, they are refused, not taken.
  System mismatched = other_seed;
  EXPECT_FALSE(detail::stored_start_roots(mismatched, kAssemblySeed));
  EXPECT_EQ(mismatched.count, other_seed.count);
}

/// The generic complex geometry's system with its roots computed afresh.
System computed_generic_system() {
  System system;
  detail::build_generic_system(system, kAssemblySeed, detail::StartRoots::kComputed);
  return system;
}

// The stored roots of the generic complex geometry are the 40 it has, as a fresh construction
// finds them (the same set: 1e-10 relative, far above the round-off ~1e-13 of roots computed
// on another machine and far below the O(1) distance of distinct roots), each once.
TEST(StoredStartRoots, GenericTableIsTheGenericSystemsRootsComputedAfresh) {
  const System computed = computed_generic_system();
  ASSERT_TRUE(computed.ready);
  ASSERT_EQ(computed.count, 40);  // a general 6-6 geometry's 40 (Husty 1996)
  System stored;
  detail::build_generic_system(stored, kAssemblySeed, detail::StartRoots::kStoredWhereKnown);
  ASSERT_TRUE(stored.ready) << "a stored root does not solve the system; the table is:\n"
                            << table_of(computed, "kGenericRootCount");
  ASSERT_EQ(stored.count, computed.count) << table_of(computed, "kGenericRootCount");
  EXPECT_EQ(stored.z_p, computed.z_p);
  EXPECT_EQ(stored.lambda0, computed.lambda0);
  for (int k = 0; k < computed.count; ++k) {
    const Vector7c& y = computed.roots[static_cast<std::size_t>(k)];
    int matches = 0;
    for (int j = 0; j < stored.count; ++j) {
      matches += (stored.roots[static_cast<std::size_t>(j)] - y).norm() <= 1e-10 * (1.0 + y.norm());
    }
    EXPECT_EQ(matches, 1) << "computed root " << k << "; the table is:\n"
                          << table_of(computed, "kGenericRootCount");
  }
  // Another seed has another chart: no stored roots.
  System other;
  detail::build_generic_system(other, kAssemblySeed + 1, detail::StartRoots::kStoredWhereKnown);
  EXPECT_FALSE(other.ready);
}

// The generator of the table of src/core/assembly/assembly_generic_roots.cpp (its header says
// how to run it).
TEST(StoredStartRoots, DISABLED_PrintsTheGenericTable) {
  const System computed = computed_generic_system();
  ASSERT_TRUE(computed.ready);
  std::cout << table_of(computed, "kGenericRootCount");
}

}  // namespace
}  // namespace tmbs
