#pragma once
/// \file
/// FORTRAN edit descriptors Fw.d, Ew.d and Iw for the menu's screens, written with fmt.
///
/// The field is right-justified in w characters as FORTRAN does, with two deliberate
/// choices:
/// - A number too wide for its field widens the field (FORTRAN would print w asterisks).
///   Before widening, the optional leading zero of a fraction is dropped as gfortran does
///   (F5.3 of -0.5 is "-.500").
/// - A negative value that rounds to zero keeps its minus sign: F12.4 of -1e-9 is
///   "     -0.0000", as gfortran prints it (and -0.0 likewise). The transcript tells the
///   engineer on which side of zero the value lies.
/// Infinity and NaN print as gfortran's "Infinity", "-Infinity" and "NaN", right-justified.

#include <string>

namespace tmbs::menu {

/// Fw.d: fixed point, d digits after the point, in at least w characters.
std::string format_f(double value, int width, int decimals);

/// Ew.d: 0.ddddE+xx (three exponent digits without the E beyond 99, as FORTRAN), in at least
/// w characters.
std::string format_e(double value, int width, int decimals);

/// Iw: an integer right-justified in at least w characters.
std::string format_i(long long value, int width);

}  // namespace tmbs::menu
