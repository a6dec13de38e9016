#pragma once
/// @file motor_table.hpp
/// The prototype's motor torques, thesis Table 3.10 (measured in the
/// prototype report cited there as [30]): supply voltage, working torque
/// T1 and stall torque T2 of the two measured motors, N m. The thesis
/// compares its joint torques with these directly (no gear ratio is given),
/// and so do we: a joint torque above the largest T1 (0.673 N m at 12 V)
/// is out of reach of the current motors.

#include <array>

namespace tripodyn::analysis {

struct MotorTorqueRow {
  double voltage;  ///< V
  double working;  ///< T1, N m
  double stall;    ///< T2, N m
};

/// Thesis Table 3.10, all twelve rows as printed.
inline constexpr std::array<MotorTorqueRow, 12> motor_table_3_10{{
    {1.0, 0.0382590, 0.0426735},
    {2.0, 0.0927045, 0.1059480},
    {3.0, 0.1721655, 0.1800135},
    {4.0, 0.2604555, 0.2594745},
    {5.0, 0.3536505, 0.3683655},
    {6.0, 0.4468455, 0.4448835},
    {7.0, 0.4468455, 0.4389975},
    {8.0, 0.4811805, 0.4821615},
    {9.0, 0.4919715, 0.4919715},
    {10.0, 0.5008005, 0.4978575},
    {11.0, 0.5473980, 0.5670180},
    {12.0, 0.6734565, 0.5645655},
}};

/// The largest working torque of Table 3.10 (12 V).
constexpr double max_working_torque() noexcept {
  double t = 0.0;
  for (const auto& r : motor_table_3_10) t = r.working > t ? r.working : t;
  return t;
}
/// The largest stall torque of Table 3.10 (11 V).
constexpr double max_stall_torque() noexcept {
  double t = 0.0;
  for (const auto& r : motor_table_3_10) t = r.stall > t ? r.stall : t;
  return t;
}

}  // namespace tripodyn::analysis
