// The closed-loop states in use: how many, and where each is in ServoVector.

#include "tmbs/control/servo.hpp"

namespace tmbs {

int servo_state_count(const ServoParameters& parameters) {
  int count = kServoActuatorOffset;
  if (parameters.actuator == ActuatorType::kLag) {
    count += 6;
  } else if (parameters.actuator == ActuatorType::kHydraulic) {
    count += 12;
  }
  if (parameters.integral) {
    count += 6;
  }
  return count;
}

int servo_state_index(int k, const ServoParameters& parameters) {
  int index = 0;
  for (int i = 0; i < kServoStateSize; ++i) {
    const bool used = i < kServoActuatorOffset ||
                      (i < kServoSpoolOffset && parameters.actuator != ActuatorType::kIdeal) ||
                      (i >= kServoSpoolOffset && i < kServoIntegralOffset &&
                       parameters.actuator == ActuatorType::kHydraulic) ||
                      (i >= kServoIntegralOffset && parameters.integral);
    if (used) {
      if (index == k) {
        return i;
      }
      ++index;
    }
  }
  return -1;
}

}  // namespace tmbs
