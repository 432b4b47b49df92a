#pragma once
/// \file
/// Branch-free sine and cosine for the batched and fast paths of the core (private header).
///
/// The argument is reduced to r in [-pi/4, pi/4] (plus rounding) by x = k pi/2 + r with pi/2 in
/// three 33-bit parts (Cody and Waite): for |k| < 2^20 the products k * part are exact and
/// x - k * kPiOver2Part1 is exact (Sterbenz), so the reduction error is below ulp(r) / 2 plus
/// |k| 8.5e-32. On |r| <= pi/4 the fdlibm kernels __kernel_sin and __kernel_cos have a
/// relative polynomial error below 2^-58, so either result is within about 1 ulp of the exact
/// value. Every operation is a lane-wise double or 64-bit integer operation without branches,
/// so loops over arrays of angles vectorise, and (with floating-point contraction off) every
/// instruction set gives the same bits. Angles with |x| > kSinCosReducedLimit or non-finite
/// ones must go to std::sin and std::cos instead.

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace tmbs::detail {

/// Largest |angle| [rad] the reduction handles: |k| <= 1e5 * 2 / pi < 2^17 < 2^20.
inline constexpr double kSinCosReducedLimit = 1e5;

/// Lanes of `a` where `mask` holds, else of `b` (a scalar bool or a vector comparison).
template <typename Real, typename Bits, typename Mask>
[[gnu::always_inline]] inline Real select(Mask mask, Real a, Real b) {
  if constexpr (std::is_same_v<Real, double>) {
    return mask ? a : b;
  } else {
    const Bits m = static_cast<Bits>(mask);
    return std::bit_cast<Real>((std::bit_cast<Bits>(a) & m) | (std::bit_cast<Bits>(b) & ~m));
  }
}

/// The kernel for a double (Bits = std::uint64_t) or a GCC vector of doubles (Bits the vector of
/// 64-bit integers of the same size): the same operations lane by lane, so the same bits.
template <typename Real, typename Bits>
[[gnu::always_inline]] inline void sin_cos_reduced_generic(Real x, Real& sin_x, Real& cos_x) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kRoundMagic = 0x1.8p52;  // adding it rounds to an integer (|value| < 2^51)
  constexpr double kPiOver2Part1 = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPiOver2Part2 = 6.07710050630396597660e-11;  // next 33 bits
  constexpr double kPiOver2Part3 = 2.02226624871116645580e-21;  // next 33 bits
  // fdlibm __kernel_sin: sin(r) ~ r + r^3 (S1 + z S2 + ... + z^5 S6), z = r^2.
  constexpr double kS1 = -1.66666666666666324348e-01;
  constexpr double kS2 = 8.33333333332248946124e-03;
  constexpr double kS3 = -1.98412698298579493134e-04;
  constexpr double kS4 = 2.75573137070700676789e-06;
  constexpr double kS5 = -2.50507602534068634195e-08;
  constexpr double kS6 = 1.58969099521155010221e-10;
  // fdlibm __kernel_cos: cos(r) ~ 1 - z/2 + z^2 (C1 + z C2 + ... + z^5 C6).
  constexpr double kC1 = 4.16666666666666019037e-02;
  constexpr double kC2 = -1.38888888888741095749e-03;
  constexpr double kC3 = 2.48015872894767294178e-05;
  constexpr double kC4 = -2.75573143513906633035e-07;
  constexpr double kC5 = 2.08757232129817482790e-09;
  constexpr double kC6 = -1.13596475577881948265e-11;

  const Real shifted = x * kTwoOverPi + kRoundMagic;
  const Real k = shifted - kRoundMagic;
  const Real r = ((x - k * kPiOver2Part1) - k * kPiOver2Part2) - k * kPiOver2Part3;

  const Real z = r * r;
  const Real sin_r_sum =
      r + (z * r) * (kS1 + z * (kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)))));
  const Real sin_r = select<Real, Bits>(z == 0.0, r, sin_r_sum);  // the sign of a zero angle
  const Real half_z = 0.5 * z;
  const Real one_minus_half_z = 1.0 - half_z;
  const Real cos_r = one_minus_half_z +
                     (((1.0 - one_minus_half_z) - half_z) +
                      z * (z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6)))))));

  // The low two bits of the shifted value are k mod 4, the quadrant of x:
  // quadrant 0: (s, c), 1: (c, -s), 2: (-s, -c), 3: (-c, s).
  const Bits quadrant = std::bit_cast<Bits>(shifted) & 3;
  const Bits swap_mask = 0 - (quadrant & 1);
  const Bits sin_r_bits = std::bit_cast<Bits>(sin_r);
  const Bits cos_r_bits = std::bit_cast<Bits>(cos_r);
  const Bits sin_sign = (quadrant & 2) << 62;
  const Bits cos_sign = ((quadrant + 1) & 2) << 62;
  sin_x = std::bit_cast<Real>(((sin_r_bits & ~swap_mask) | (cos_r_bits & swap_mask)) ^ sin_sign);
  cos_x = std::bit_cast<Real>(((cos_r_bits & ~swap_mask) | (sin_r_bits & swap_mask)) ^ cos_sign);
}

/// sin(x) and cos(x) for |x| <= kSinCosReducedLimit, within about 1 ulp (see the file comment).
[[gnu::always_inline]] inline void sin_cos_reduced(double x, double& sin_x, double& cos_x) {
  sin_cos_reduced_generic<double, std::uint64_t>(x, sin_x, cos_x);
}

/// Four doubles and four 64-bit integers in one vector (GCC's vector extension).
using Lanes4 = double __attribute__((vector_size(32)));
using Bits4 = std::int64_t __attribute__((vector_size(32)));

/// The sines and cosines of three angles (EUx, EUy, EUz) [rad]: the kernels side by side in one
/// vector of four lanes (the fourth a zero), the same bits as three scalar kernels; angles the
/// reduction does not cover (large or not finite) are redone by libm. (A template, Real =
/// Lanes4, so that only the translation units that call it, built for vector instructions,
/// instantiate the kernel on vectors.)
template <typename Real, typename Bits = Bits4>
[[gnu::always_inline]] inline void sin_cos_angles(double x, double y, double z, Real& sin_angle,
                                                  Real& cos_angle) {
  const Real angle = {x, y, z, 0.0};
  sin_cos_reduced_generic<Real, Bits>(angle, sin_angle, cos_angle);
  for (int axis = 0; axis < 3; ++axis) {
    if (!(std::abs(angle[axis]) <= kSinCosReducedLimit)) {
      sin_angle[axis] = std::sin(angle[axis]);
      cos_angle[axis] = std::cos(angle[axis]);
    }
  }
}

/// R_BP = Rz Ry Rx (report Eq 4) in the closed form of rotation_BP, from the sines and cosines
/// of sin_cos_angles (lanes 0, 1, 2: EUx, EUy, EUz); the same operations in the same order for
/// every caller, so that actuator_lengths and the fast solver give the batch's bits.
struct RotationEntries {
  double r[3][3];
};
template <typename Real>
[[gnu::always_inline]] inline RotationEntries rotation_from_sin_cos(const Real& s, const Real& c) {
  const double sx = s[0];
  const double cx = c[0];
  const double sy = s[1];
  const double cy = c[1];
  const double sz = s[2];
  const double cz = c[2];
  return {{{cz * cy, -sz * cx + sy * cz * sx, sz * sx + sy * cz * cx},
           {cy * sz, cz * cx + sz * sy * sx, -cz * sx + sz * sy * cx},
           {-sy, cy * sx, cy * cx}}};
}

}  // namespace tmbs::detail
