#pragma once
/// DIS orientation (psi, theta, phi relative to ECEF) <-> true heading, pitch, bank at a point,
/// and NED <-> ECEF vectors.           Seed 2.8 eq. 2.97-2.98; ch2 digest §14; dis.md §2.1.
///
/// DIS Euler angles are the 3-2-1 (z-y-x) rotation from the ECEF axes to the body axes (x nose,
/// y right wing, z down): R_ecef_to_body = R_ned_to_body(H, P, R) * R_ecef_to_ned(lat, lon),
/// psi = atan2(M12, M11), theta = -asin(M13), phi = atan2(M23, M33) (1-based row, column).
/// Inputs: geodetic latitude and longitude [rad]; heading true, clockwise from north [rad];
/// pitch nose up + [rad]; bank right wing down + [rad]. Valid everywhere, poles included.
/// Gimbal lock (body x-axis parallel to the earth's axis, e.g. level due north on the equator):
/// theta = -+pi/2 and only psi - phi (or psi + phi) is defined; we return phi = 0 and put the
/// whole rotation into psi, never NaN. Same rule in reverse when the nose points straight up.
/// Accuracy: round trip and GeographicLib::LocalCartesian agreement within 1e-9 rad in double
/// (tests/dis/orientation_test.cpp); float32 on the wire adds ~1e-7 rad.

#include <Eigen/Core>

namespace tgf::dis {

/// True heading, pitch and bank in the local NED frame [rad].
struct Attitude {
  double heading_rad = 0.0;  ///< true, clockwise from north, [0, 2 pi)
  double pitch_rad = 0.0;    ///< nose up +, [-pi/2, pi/2]
  double bank_rad = 0.0;     ///< right wing down +, (-pi, pi]
};

/// DIS Euler angles relative to ECEF [rad].
struct DisEuler {
  double psi_rad = 0.0;    ///< (-pi, pi]
  double theta_rad = 0.0;  ///< [-pi/2, pi/2]
  double phi_rad = 0.0;    ///< (-pi, pi]
};

/// The sines and cosines of a heading, pitch and bank, for a caller that has them already.
struct AttitudeTrig {
  double sin_heading = 0.0, cos_heading = 1.0;
  double sin_pitch = 0.0, cos_pitch = 1.0;
  double sin_bank = 0.0, cos_bank = 1.0;
};
AttitudeTrig attitude_trig(const Attitude& att);

/// 3-2-1 rotation matrix for yaw a, pitch b, roll c: rotates parent components into child
/// components (rows are the child axes in the parent frame).
Eigen::Matrix3d R_parent_to_child(double yaw_rad, double pitch_rad, double roll_rad);
/// The same from the angles' sines and cosines (the same bits when they are std::sin/cos's).
Eigen::Matrix3d R_parent_to_child(const AttitudeTrig& t);
/// Its inverse: 3-2-1 angles of a rotation matrix (gimbal-lock rule above).
void euler_321(const Eigen::Matrix3d& R_parent_to_child, double& yaw_rad, double& pitch_rad,
               double& roll_rad);

/// R_ecef_to_body from DIS angles, and back.
Eigen::Matrix3d R_ecef_to_body(const DisEuler& e);
DisEuler dis_euler(const Eigen::Matrix3d& R_ecef_to_body);

/// Heading/pitch/bank at (lat, lon) -> DIS angles.
DisEuler orientation_forward(double lat_rad, double lon_rad, const Attitude& att);
/// DIS angles at (lat, lon) -> heading [0, 2 pi), pitch, bank.
Attitude orientation_reverse(double lat_rad, double lon_rad, const DisEuler& e);

/// NED vector at (lat, lon) in ECEF axes (eq. 2.98), and back (eq. 2.97).
Eigen::Vector3d ned_to_ecef(double lat_rad, double lon_rad, const Eigen::Vector3d& v_ned);
Eigen::Vector3d ecef_to_ned(double lat_rad, double lon_rad, const Eigen::Vector3d& v_ecef);

/// Body angular velocity (p, q, r) from Euler angle rates of heading/pitch/bank [rad/s]
/// (standard 3-2-1 kinematics; the transport rate of the local frame is ignored, < 1e-4 rad/s
/// for aircraft). This is what the DR angular velocity field carries.
Eigen::Vector3d body_rates(const Attitude& att, double heading_rate_radps, double pitch_rate_radps,
                           double bank_rate_radps);

/// Rotation angle between two attitudes given as matrices [rad], in [0, pi].
double rotation_angle_between(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

}  // namespace tgf::dis
