#pragma once
/// \file
/// Failures of the core as values (no exceptions, no printing).

#include <string_view>

namespace tmbs {

/// Outcome of a core computation that can fail.
enum class Status {
  kOk,                ///< the result is valid
  kSingularMatrix,    ///< a matrix to be inverted is singular or too ill-conditioned
  kNonFinite,         ///< an input or an iterate is not a finite number
  kNotConverged,      ///< the iteration cap was reached before the tolerance was met
  kEulerSingularity,  ///< EUy at +/-90 deg: the Euler-angle rates are undefined
  kBelowBase,         ///< the platform origin is at or below the base plane
  kOutsideStroke,     ///< an actuator length is outside its stroke limits
  kInvalidArgument,   ///< an argument is out of its domain (e.g. a negative count)
};

/// A short English description of a status, for messages.
constexpr std::string_view describe(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kSingularMatrix:
      return "singular matrix";
    case Status::kNonFinite:
      return "non-finite value";
    case Status::kNotConverged:
      return "did not converge";
    case Status::kEulerSingularity:
      return "Euler-angle singularity (EUy at +/-90 deg)";
    case Status::kBelowBase:
      return "platform at or below the base plane";
    case Status::kOutsideStroke:
      return "actuator length outside its stroke limits";
    case Status::kInvalidArgument:
      return "invalid argument";
  }
  return "unknown status";
}

}  // namespace tmbs
