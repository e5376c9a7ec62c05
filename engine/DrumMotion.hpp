#pragma once
// Prescribed rotation of the kinematic drum bodies about the +z axis through the origin:
// zero before start_time_s, a linear ramp to speed over ramp_time_s, then constant.
// Positive speed is counter-clockwise seen from the front panel (+z).
#include <Eigen/Geometry>
#include <cmath>

namespace tumble {

struct DrumMotion {
  double speed_rpm = 0;      // rev/min
  double start_time_s = 0;   // s, simulated time at which the rotation starts
  double ramp_time_s = 0;    // s, >= 0

  double target_omega() const { return speed_rpm * 2.0 * M_PI / 60.0; }  // rad/s

  double omega(double t) const {  // rad/s
    const double s = t - start_time_s;
    if (s <= 0) return 0;
    if (ramp_time_s > 0 && s < ramp_time_s) return target_omega() * s / ramp_time_s;
    return target_omega();
  }

  double angle(double t) const {  // rad, closed form (no accumulated round-off)
    const double s = t - start_time_s;
    if (s <= 0) return 0;
    const double w = target_omega();
    if (ramp_time_s > 0 && s < ramp_time_s) return 0.5 * w * s * s / ramp_time_s;
    return 0.5 * w * ramp_time_s + w * (s - ramp_time_s);
  }

  double revolutions(double t) const { return angle(t) / (2.0 * M_PI); }

  Eigen::Isometry3d transform(double t) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(angle(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return T;
  }
};

}  // namespace tumble
