#include "dis/orientation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/earth.h"
#include "core/units.h"

namespace tgf::dis {

AttitudeTrig attitude_trig(const Attitude& att) {
  return {std::sin(att.heading_rad), std::cos(att.heading_rad), std::sin(att.pitch_rad),
          std::cos(att.pitch_rad),   std::sin(att.bank_rad),    std::cos(att.bank_rad)};
}

Eigen::Matrix3d R_parent_to_child(double yaw_rad, double pitch_rad, double roll_rad) {
  return R_parent_to_child(attitude_trig(Attitude{yaw_rad, pitch_rad, roll_rad}));
}

Eigen::Matrix3d R_parent_to_child(const AttitudeTrig& t) {
  const double cy = t.cos_heading, sy = t.sin_heading;
  const double cp = t.cos_pitch, sp = t.sin_pitch;
  const double cr = t.cos_bank, sr = t.sin_bank;
  Eigen::Matrix3d R;
  R << cp * cy, cp * sy, -sp,                                   //
      sr * sp * cy - cr * sy, sr * sp * sy + cr * cy, sr * cp,  //
      cr * sp * cy + sr * sy, cr * sp * sy - sr * cy, cr * cp;
  return R;
}

void euler_321(const Eigen::Matrix3d& R, double& yaw_rad, double& pitch_rad, double& roll_rad) {
  const double s = std::clamp(-R(0, 2), -1.0, 1.0);
  // Below ~1e-10 the first row's horizontal part is round-off: psi and phi are then
  // coupled and we fold the rotation into yaw (phi = 0). Rows 2/3 at lock:
  // R(1,0) = sin(roll)sin(pitch)cos(yaw) - cos(roll)sin(yaw) -> -sin(yaw - s*roll) at roll=0.
  const double c = std::hypot(R(0, 0), R(0, 1));
  if (c < 1e-10) {
    pitch_rad = std::copysign(std::numbers::pi / 2.0, s);
    roll_rad = 0.0;
    yaw_rad = std::atan2(-R(1, 0), R(1, 1));
    return;
  }
  pitch_rad = std::atan2(s, c);
  yaw_rad = std::atan2(R(0, 1), R(0, 0));
  roll_rad = std::atan2(R(1, 2), R(2, 2));
}

Eigen::Matrix3d R_ecef_to_body(const DisEuler& e) {
  return R_parent_to_child(e.psi_rad, e.theta_rad, e.phi_rad);
}

DisEuler dis_euler(const Eigen::Matrix3d& R) {
  DisEuler e;
  euler_321(R, e.psi_rad, e.theta_rad, e.phi_rad);
  return e;
}

DisEuler orientation_forward(double lat_rad, double lon_rad, const Attitude& att) {
  const Eigen::Matrix3d R_ned_to_body =
      R_parent_to_child(att.heading_rad, att.pitch_rad, att.bank_rad);
  return dis_euler(R_ned_to_body * earth::R_ecef_to_ned(lat_rad, lon_rad));
}

Attitude orientation_reverse(double lat_rad, double lon_rad, const DisEuler& e) {
  const Eigen::Matrix3d R_ned_to_body = R_ecef_to_body(e) * earth::R_ned_to_ecef(lat_rad, lon_rad);
  Attitude a;
  euler_321(R_ned_to_body, a.heading_rad, a.pitch_rad, a.bank_rad);
  a.heading_rad = units::wrap_2pi(a.heading_rad);
  return a;
}

Eigen::Vector3d ned_to_ecef(double lat_rad, double lon_rad, const Eigen::Vector3d& v_ned) {
  return earth::R_ned_to_ecef(lat_rad, lon_rad) * v_ned;
}

Eigen::Vector3d ecef_to_ned(double lat_rad, double lon_rad, const Eigen::Vector3d& v_ecef) {
  return earth::R_ecef_to_ned(lat_rad, lon_rad) * v_ecef;
}

Eigen::Vector3d body_rates(const Attitude& att, double heading_rate_radps, double pitch_rate_radps,
                           double bank_rate_radps) {
  const double sp = std::sin(att.pitch_rad), cp = std::cos(att.pitch_rad);
  const double sr = std::sin(att.bank_rad), cr = std::cos(att.bank_rad);
  return {bank_rate_radps - heading_rate_radps * sp,
          pitch_rate_radps * cr + heading_rate_radps * cp * sr,
          -pitch_rate_radps * sr + heading_rate_radps * cp * cr};
}

double rotation_angle_between(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  const double c = std::clamp(((R_a * R_b.transpose()).trace() - 1.0) / 2.0, -1.0, 1.0);
  // acos loses precision near 0; the skew part gives sin(angle) accurately there.
  const Eigen::Matrix3d D = R_a * R_b.transpose();
  const double s = 0.5 * std::sqrt((D(2, 1) - D(1, 2)) * (D(2, 1) - D(1, 2)) +
                                   (D(0, 2) - D(2, 0)) * (D(0, 2) - D(2, 0)) +
                                   (D(1, 0) - D(0, 1)) * (D(1, 0) - D(0, 1)));
  return std::atan2(s, c);
}

}  // namespace tgf::dis
