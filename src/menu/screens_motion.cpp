// The screens of options 1 to 3: actuator lengths, the net torque and force, actuator rates.

#include "tmbs/menu/screens.hpp"

#include <fmt/core.h>
#include <fmt/ostream.h>

#include "screen_format.hpp"
#include "tmbs/menu/fortran_format.hpp"

namespace tmbs::menu::screens {

using detail::actuator_row;
using detail::blank_lines;
using detail::stroke_flag;
using detail::three_f12_4;

void actuator_lengths(std::ostream& out, const ActuatorState& state,
                      const std::optional<StrokeLimits>& stroke) {
  blank_lines(out, 4);  // FORMAT 667: (////,' ***** ACTUATOR LENGTHS *****')
  out << " ***** ACTUATOR LENGTHS *****\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    // FORMAT 1999: (' ACTUATOR LEG COMMAND L',I1,' = ',F12.4,4X,' LENGTH= ',F12.4)
    fmt::print(out, " ACTUATOR LEG COMMAND L{} = {}     LENGTH= {}{}\n", i + 1,
               format_f(state.leg_command(i), 12, 4), format_f(state.length(i), 12, 4),
               stroke_flag(stroke, state.length(i)));
  }
}

void ask_forces(std::ostream& out) {
  blank_lines(out, 2);  // FORMAT 418
  out << " Enter the 6 actuator FORCES separated for actuator 1,2,3,4,5,6\n";
}

void wrench(std::ostream& out, const PlatformWrench& wrench) {
  for (int i = 0; i < kActuatorCount; ++i) {
    // FORMAT 446: (//,' TORQUE FROM ACT',I1,' EUx= ',F12.4,' EUy=',F12.4,' EUz= ',F12.4)
    blank_lines(out, 2);
    fmt::print(out, " TORQUE FROM ACT{} EUx= {} EUy={} EUz= {}\n", i + 1,
               format_f(wrench.torque_P(0, i), 12, 4), format_f(wrench.torque_P(1, i), 12, 4),
               format_f(wrench.torque_P(2, i), 12, 4));
  }
  // FORMAT 444: (//,' INSTANTANIOUS TORQUE ',/,' (PLATFORM CORDS)',/,' X= ',F15.6,...,//,
  // ' INSTANTANIOUS FORCE ',/,' (BASE CORDS)',/,' X= ',F15.6,...,///,' HIT RETURN ...')
  blank_lines(out, 2);
  fmt::print(out, " INSTANTANIOUS TORQUE\n (PLATFORM CORDS)\n X= {} Y= {} Z= {}\n",
             format_f(wrench.net_torque_P.x(), 15, 6), format_f(wrench.net_torque_P.y(), 15, 6),
             format_f(wrench.net_torque_P.z(), 15, 6));
  fmt::print(out, "\n INSTANTANIOUS FORCE\n (BASE CORDS)\n X= {} Y= {} Z= {}\n",
             format_f(wrench.net_force_B.x(), 15, 6), format_f(wrench.net_force_B.y(), 15, 6),
             format_f(wrench.net_force_B.z(), 15, 6));
}

void angular_accelerations(std::ostream& out, const Eigen::Vector3d& angular_acceleration_P) {
  for (int k = 0; k < 3; ++k) {  // FORMAT 789: (' ANGACp(1,',I1,')',4X,F12.8)
    fmt::print(out, " ANGACp(1,{})    {}\n", k + 1, format_f(angular_acceleration_P(k), 12, 8));
  }
}

void ask_angular_velocity(std::ostream& out) {
  blank_lines(out, 2);  // FORMAT 510
  out << " Enter ANGULAR Velocities /PLATFORM Cordinates (In RAD/s)\n"
         " (x,y, and z Separated by commas)\n";
}

void ask_linear_velocity(std::ostream& out) {
  // FORMAT 516: (' Enter LINEAR Velocities/BASE CORDS',/,' (x,y, and z Separated by commas)')
  out << " Enter LINEAR Velocities/BASE CORDS\n (x,y, and z Separated by commas)\n";
}

void actuator_unit_vectors(std::ostream& out, const ActuatorState& state,
                           const std::optional<StrokeLimits>& stroke) {
  blank_lines(out, 4);  // FORMAT 5789: (////,' ACTUATOR VECTOR:',///)
  out << " ACTUATOR VECTOR:\n";
  blank_lines(out, 3);
  for (int i = 0; i < kActuatorCount; ++i) {
    // FORMAT 402: (' ACT ',I1,3X,'MAGNITUDE= ',F9.3,3X,' ACTUATOR UNIT ',' X= ',F6.3,1X,
    // 'Y= ',F6.3,1X,'Z= ',F6.3)
    fmt::print(out, " ACT {}   MAGNITUDE= {}    ACTUATOR UNIT  X= {} Y= {} Z= {}{}\n", i + 1,
               format_f(state.length(i), 9, 3), format_f(state.u_BiPi_B(0, i), 6, 3),
               format_f(state.u_BiPi_B(1, i), 6, 3), format_f(state.u_BiPi_B(2, i), 6, 3),
               stroke_flag(stroke, state.length(i)));
  }
}

void point_velocities(std::ostream& out, const ActuatorRates& rates) {
  // FORMAT 9624: (///////,' LINEAR POINT VELOCITIES',' ON PLATFORM',//,18X,
  // ' SWIVEL POINT VELOCITY (XYZ) ',15X,'ACTUATOR VELOCITY',//)
  blank_lines(out, 7);
  out << " LINEAR POINT VELOCITIES ON PLATFORM\n\n";
  out << std::string(18, ' ') << " SWIVEL POINT VELOCITY (XYZ) " << std::string(15, ' ')
      << "ACTUATOR VELOCITY\n";
  blank_lines(out, 2);
  for (int i = 0; i < kActuatorCount; ++i) {
    fmt::print(out, " ACTUATOR({}){}        {}\n", i + 1, three_f12_4(rates.v_BPi_B.col(i)),
               format_f(rates.length_rate(i), 12, 4));
  }
}

}  // namespace tmbs::menu::screens
