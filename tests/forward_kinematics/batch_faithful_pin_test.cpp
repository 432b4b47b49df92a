// Pins the faithful path, the solver whose numbers the menu prints: at two poses, the actuator
// lengths, S, S^-1 and D with the menu's mass, and the Newton-Raphson pose, iteration count and
// reciprocal condition from the original guess, as hexadecimal floats of the scalar core's
// results, so that work on the fast paths (which share its code) cannot change them. The pins
// are on the TMBS of 9 in half spacings (make_geometry without CONFIG's literal half angles,
// docs/geometry.md), which make_geometry builds bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs {
namespace {

struct PinnedPose {
  std::array<double, 6> dof;     // (EUx, EUy, EUz, X, Y, Z)
  std::array<double, 6> length;  // actuator_lengths
  std::array<double, 36> S;      // rate_matrices(...).S, column-major
  std::array<double, 36> S_inv;  // .S_inv, column-major
  std::array<double, 36> D;      // .D with the menu's mass, column-major
  std::array<double, 6> w;       // solve_forward_kinematics from the original guess, defaults
  int iterations;                // its iterations
  double reciprocal_condition;   // rate_matrices(...).reciprocal_condition
};

// clang-format off
const PinnedPose kPinned[] = {
    {
      // dof
      {0x1.999999999999ap-4, -0x1.999999999999ap-3, 0x1.3333333333333p-2, 0x1.4p+3, -0x1.4p+4, 0x1.ep+3},
      // length
      {0x1.497ef1c8539cep+7, 0x1.8357f333abdb4p+7, 0x1.020f4f1e056d7p+7, 0x1.7a4d09f085cf6p+7, 0x1.64e01a043aeaep+7, 0x1.8261a75404bc5p+7},
      // S
      {-0x1.3806014598f3p+6, -0x1.a6958a5e32f18p+5, -0x1.f252fc93141f8p+2, 0x1.b4da100c99d7p+2, 0x1.2bb569cea6bc8p+6, 0x1.0ec5624311a4bp+6, -0x1.b79f915a1b605p+5, -0x1.872c991a1e2d2p+4, 0x1.58a770a4e353cp+6, 0x1.2e235ee70116ap+6, -0x1.156e8c939a7f7p+5, -0x1.7d8040c470decp+5, -0x1.b422cb56f122dp+4, 0x1.1e1395573875bp+6, -0x1.5a218c2f733e2p+5, 0x1.00b2976cbd4cfp+6, -0x1.c34eda6689f47p+5, 0x1.5e5d79ace85a9p+5, -0x1.b5265c7a586f1p-3, 0x1.5db033db52354p-1, -0x1.46fb89ad238a1p-4, -0x1.590d5ec422919p-4, 0x1.b113e8a1e2ba4p-2, -0x1.c9a52b376290ap-2, -0x1.bcb996aaae0e8p-2, 0x1.8fd1b2a14674bp-4, 0x1.6e0cf535ea928p-2, -0x1.8548f4c4310c9p-1, -0x1.8cd24c00471d6p-3, 0x1.580e5dbb9bdb4p-2, 0x1.c00e9f26cf965p-1, 0x1.72a081d928754p-1, 0x1.dc6b4975ff1d8p-1, 0x1.49c24147757c6p-1, 0x1.c539afb847c79p-1, 0x1.a87d1486b2562p-1},
      // S_inv
      {-0x1.239957b3f358fp-8, -0x1.952ba5d385d23p-9, -0x1.39075da21cdb5p-9, -0x1.9759d6f71aae1p-2, -0x1.41d8db70e2a46p-2, 0x1.cbf06d3eb4a95p-3, -0x1.2efec5c59c5f4p-9, -0x1.8c64877390aecp-11, 0x1.f2c6d70dd8861p-9, 0x1.472a7111a4972p-1, 0x1.3037b3bdd7f75p-2, 0x1.58ab783196912p-3, -0x1.aab44935d4e9fp-10, 0x1.3705ce8a96b1cp-8, -0x1.569629b0d45fap-9, -0x1.2d2a035676ef4p-4, 0x1.fff65cd8d90c8p-2, 0x1.34efc35128d81p-2, 0x1.9a1497e904972p-10, 0x1.a0be8a1964184p-9, 0x1.92b53e98b9c08p-9, -0x1.93cbf0029f025p-4, -0x1.444d81993f669p-1, 0x1.8ae4293ab8b9p-4, 0x1.1c5770f10bedp-8, -0x1.659899bb697afp-10, -0x1.cdfc600775a5ap-9, 0x1.0d924d09d1792p-1, -0x1.40c9135bd0348p-2, 0x1.5061fd835fca6p-3, 0x1.611dc04b1a325p-9, -0x1.3ccb5c8799943p-9, 0x1.cbd6e9d88f11ap-9, -0x1.1507420997335p-1, 0x1.59de7b645992fp-2, 0x1.ddcc52e28e595p-3},
      // D
      {0x1.25103ebd2bfe8p+7, -0x1.2311b03230c76p+7, -0x1.be40219504b78p+4, 0x1.dffacf8f8c2f6p+6, -0x1.150b2b936d92ep+5, 0x1.29be70125f75bp+6, -0x1.2311b03230c76p+7, 0x1.f0358c7d24658p+7, 0x1.18f437f464021p+6, -0x1.b46cbe9552c25p+6, 0x1.f3b0a524a6e5bp+6, -0x1.7d3ccfab4bc4bp+6, -0x1.be40219504b7ap+4, 0x1.18f437f464022p+6, 0x1.4952b0c5fcdd2p+7, -0x1.073cd1d538db2p+7, -0x1.102f695a7fa94p+6, 0x1.01900cea497d2p+7, 0x1.dffacf8f8c2f6p+6, -0x1.b46cbe9552c25p+6, -0x1.073cd1d538db2p+7, 0x1.8da8e9e75da9dp+7, 0x1.2be1dfac49b15p+6, -0x1.fd5daa8f0dc22p+5, -0x1.150b2b936d92ep+5, 0x1.f3b0a524a6e5ap+6, -0x1.102f695a7fa94p+6, 0x1.2be1dfac49b14p+6, 0x1.7e8d12ade179ap+7, -0x1.4b7ebea343eabp+7, 0x1.29be70125f75ap+6, -0x1.7d3ccfab4bc4ap+6, 0x1.01900cea497d3p+7, -0x1.fd5daa8f0dc22p+5, -0x1.4b7ebea343eabp+7, 0x1.b4e434496b5edp+7},
      // w
      {0x1.9999999999995p-4, -0x1.999999999999ep-3, 0x1.3333333333333p-2, 0x1.400000000000dp+3, -0x1.4000000000006p+4, 0x1.1975c28f5c28fp+7},
      6, 0x1.8fe976c5338a8p-9},
    {
      // dof
      {-0x1.6666666666666p-2, 0x1p-2, -0x1.999999999999ap-5, -0x1.ep+4, 0x1.4p+2, -0x1.9p+4},
      // length
      {0x1.45309d6ad7eedp+7, 0x1.1bb2128a5cb0dp+7, 0x1.5dc92e66368bcp+7, 0x1.3ef31d0c348c3p+7, 0x1.6609cdc9eeb29p+6, 0x1.12b45cf091eebp+7},
      // S
      {-0x1.d0a8ea2d0a8f8p+4, -0x1.5dbdbf1716faap+6, -0x1.c516a1e209356p+2, 0x1.f330d30e7bec7p+1, 0x1.f8d64bd6c9709p+5, 0x1.ed577ea8ac296p+4, -0x1.4756f27476bdap+4, -0x1.43bedc8d3b8d8p+5, 0x1.395e29ce1c97p+6, 0x1.5940de6e4d362p+5, -0x1.d3503e0ec3befp+4, -0x1.5b8b96034ad3bp+4, -0x1.74f4c2b58aeb4p+6, 0x1.235d12968544ep+4, -0x1.2ec8ace2d336ep+5, 0x1.3afffe83d4f3dp+6, -0x1.0f08c2cec3a32p+6, 0x1.6a927e946a85dp+6, -0x1.2dd7e8ebc6fcfp-1, 0x1.ef5b17d0f04b5p-2, -0x1.4753a6598539p-2, -0x1.6b56dffc2e7bep-2, 0x1.614737b044bb2p-1, -0x1.7c5787a56fa89p-1, -0x1.9e9d6c2023ce7p-2, 0x1.afda823b9b451p-3, 0x1.32d75211b1df3p-1, -0x1.116edfded3b4bp-1, -0x1.125241525c68fp-2, 0x1.05e41b300369dp-1, 0x1.65da2806c3167p-1, 0x1.b2e80854ca1a6p-1, 0x1.77c665805e7bdp-1, 0x1.88e7b8ae96b8fp-1, 0x1.5846792b7fdb3p-1, 0x1.ba40fadb729bbp-2},
      // S_inv
      {-0x1.eb3773f2d5bf6p-10, -0x1.ab565b41f635bp-9, -0x1.ea80a4b81f09p-9, -0x1.1f9eca7041e1ap-1, -0x1.1fa6d15014aacp-2, 0x1.f25cc41ed2a18p-4, -0x1.5365e1cd09857p-8, -0x1.39bc30fcf1286p-9, 0x1.80ed5fd41078p-10, 0x1.4208b225461bbp-2, 0x1.638d50c4436edp-3, 0x1.1b1c5d44ca63fp-2, 0x1.bf05ab3694deep-14, 0x1.95736bb29935fp-8, -0x1.0f3bac437aab2p-9, 0x1.d2381bfac5c51p-6, 0x1.ef73db8e74b7fp-2, 0x1.b5c8ec8e55915p-3, -0x1.6755993a8579ap-17, 0x1.175afc0170cadp-8, 0x1.d9a5f10e85b4bp-9, 0x1.027c778f5f98p-5, -0x1.45b9bd241dac5p-1, 0x1.0ed02fa724ea8p-2, 0x1.8afe6bbc5b877p-8, -0x1.d39a608583a1fp-10, -0x1.2a1775916c483p-10, 0x1.76779edf3dc68p-2, -0x1.10a681452d45p-8, 0x1.6907c935a41a2p-2, 0x1.e15236f128bb5p-9, -0x1.5d10f2d5b4387p-8, 0x1.0aa2b857eeea5p-9, -0x1.8863e45ac4ea6p-2, 0x1.b60fe67865122p-2, 0x1.8a9015b2cf0fbp-3},
      // D
      {0x1.84ae02b9ca81fp+7, -0x1.6613ca75637e5p+6, -0x1.da667b1fee1edp+5, 0x1.60856c1063f56p+6, -0x1.2dd775d490a3ep+6, 0x1.ba4102e9021bfp+5, -0x1.6613ca75637e6p+6, 0x1.89f9aaec3656cp+6, 0x1.1807ef8799396p+6, -0x1.9a359464923p+3, 0x1.85e6bf2d79572p+6, 0x1.a34a3fd0c295p+1, -0x1.da667b1fee1edp+5, 0x1.1807ef8799396p+6, 0x1.0c98980f7e143p+7, -0x1.d2c4dcfd33e14p+6, 0x1.376966b89a6f4p+5, 0x1.b3328e5d88422p+6, 0x1.60856c1063f56p+6, -0x1.9a359464923p+3, -0x1.d2c4dcfd33e12p+6, 0x1.c329be353ac7ap+7, 0x1.8b5b4b4aac766p+5, -0x1.b753a6ff3e2adp+6, -0x1.2dd775d490a3ep+6, 0x1.85e6bf2d79572p+6, 0x1.376966b89a6f4p+5, 0x1.8b5b4b4aac765p+5, 0x1.edc7fd9ceb55fp+6, -0x1.08b247b3224eap+5, 0x1.ba4102e9021cp+5, 0x1.a34a3fd0c295p+1, 0x1.b3328e5d88422p+6, -0x1.b753a6ff3e2adp+6, -0x1.08b247b3224ecp+5, 0x1.5df172fa18ec3p+7},
      // w
      {-0x1.6666666666667p-2, 0x1.0000000000001p-2, -0x1.99999999999a8p-5, -0x1.ep+4, 0x1.3ffffffffffefp+2, 0x1.92eb851eb851ep+6},
      7, 0x1.4e438308f64d5p-9},
};
// clang-format on

/// Every entry within 1e-15 of the largest entry's magnitude (a few ulps: the bound the faithful
/// path may move by at most, e.g. through a compiler's different but exact reordering).
template <std::size_t N>
void expect_pinned(const double* actual, const std::array<double, N>& pinned, const char* what) {
  double scale = 0.0;
  for (const double value : pinned) {
    scale = std::max(scale, std::abs(value));
  }
  for (std::size_t k = 0; k < N; ++k) {
    EXPECT_NEAR(actual[k], pinned[k], 1e-15 * scale) << what << " entry " << k;
  }
}

TEST(FaithfulPin, LengthsRateMatricesAndNewtonRaphsonAreUnchanged) {
  ConfigParameters half_spacings = tmbs_config_parameters();
  half_spacings.base_half_angle_deg.reset();  // 9 in, asin(9 / 125)
  half_spacings.platform_half_angle_deg.reset();
  const Geometry geometry = make_geometry(half_spacings);
  const MassProperties mass = tmbs_mass_properties();
  for (const PinnedPose& pinned : kPinned) {
    const Pose pose = Pose::from_vector(Eigen::Map<const Vector6d>(pinned.dof.data()));
    const Vector6d length = actuator_lengths(geometry, pose);
    expect_pinned(length.data(), pinned.length, "length");
    const ActuatorState state = actuator_state(geometry, pose);
    expect_pinned(state.length.data(), pinned.length, "state.length");
    const RateMatrices matrices = rate_matrices(geometry, state, mass.inertia_P, mass.mass_menu);
    ASSERT_EQ(matrices.status, Status::kOk);
    expect_pinned(matrices.S.data(), pinned.S, "S");
    expect_pinned(matrices.S_inv.data(), pinned.S_inv, "S_inv");
    expect_pinned(matrices.D.data(), pinned.D, "D");
    // The estimate is only compared with a threshold: 1e-12 relative is ample.
    EXPECT_NEAR(matrices.reciprocal_condition, pinned.reciprocal_condition,
                1e-12 * pinned.reciprocal_condition);
    const Vector6d pinned_length = Eigen::Map<const Vector6d>(pinned.length.data());
    const ForwardKinematicsResult result =
        solve_forward_kinematics(geometry, pinned_length, ForwardKinematicsOptions{});
    ASSERT_EQ(result.status, Status::kOk);
    EXPECT_EQ(result.iterations, pinned.iterations);
    expect_pinned(result.w.data(), pinned.w, "w");
  }
}

}  // namespace
}  // namespace tmbs
