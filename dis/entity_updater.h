#pragma once
/// Per-entity DIS output: turns one aircraft's state each tick into an Entity State PDU (and an
/// IFF PDU) when the receivers need one, and into the final deactivated PDU when it leaves.
///                                               dis.md §2, §3 (sender algorithm), §4.
///
/// Inputs are geodetic / NED in SI (ch2 digest §7, §14): position (lat, lon [rad], h above the
/// ellipsoid [m]), velocity and acceleration NED [m/s, m/s^2], true heading / pitch / bank [rad],
/// body rates [rad/s], appearance, and the transponder with the pressure altitude [m] for Mode C.
/// An ESPDU is due as DeadReckoningModel::check says; an IFF PDU goes with the first, heartbeat
/// and final ESPDUs, at least once per heartbeat period of its own, and whenever the
/// transponder's output (codes, Mode C, ident, on/off) changes.
/// Heartbeat phase: the first heartbeat (ESPDU and IFF) after the first PDU comes after
/// (1 - heartbeat_phase(entity_number)) heartbeat periods, every later one a full period after
/// the last PDU, so aircraft created in the same tick spread their heartbeats evenly over the
/// period instead of all sending them in one tick (issue 13). DR-threshold updates stay
/// immediate; no interval between heartbeats exceeds the period.
/// Timestamps increase strictly per entity (timestamp.h). update() does not allocate, lock, log
/// or throw. Proven by tests/dis/entity_updater_test.cpp, dead_reckoning_test.cpp and
/// tests/dis_alloc (no allocation).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

#include "core/earth.h"
#include "dis/appearance.h"
#include "dis/dead_reckoning.h"
#include "dis/entity_state_pdu.h"
#include "dis/iff_pdu.h"
#include "dis/orientation.h"
#include "dis/timestamp.h"

namespace tgf::dis {

/// Publisher-wide settings (DESIGN.md "DIS defaults").
struct DisSettings {
  ProtocolVersion version = ProtocolVersion::v7;
  std::uint8_t exercise_id = 1;
  std::uint16_t site = 1;
  std::uint16_t application = 1;
  TimeReference time_reference = TimeReference::absolute;
  DrAlgorithm dr_algorithm = DrAlgorithm::rvw;
  DrThresholds thresholds;
  ForceId force = ForceId::neutral;
};

/// The entity's heartbeat phase in [0, 1): the fractional part of n times the golden ratio
/// conjugate (a Weyl sequence), so any run of consecutive entity numbers divides the period
/// into nearly equal gaps (three-gap theorem) at any tick rate.
double heartbeat_phase(std::uint16_t entity_number);

/// One aircraft's state for one tick.
struct EntityFrame {
  earth::Geodetic position;
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ned_mps2 = Eigen::Vector3d::Zero();
  Attitude attitude;
  /// attitude's sines and cosines when the caller has them (server::frame_of does: the model
  /// took them for the step's outputs); otherwise the updater takes them.
  bool has_attitude_trig = false;
  AttitudeTrig attitude_trig;
  Eigen::Vector3d w_body_radps = Eigen::Vector3d::Zero();
  AirAppearance appearance;
  double pressure_alt_m = 0.0;  ///< for Mode C
  bool has_transponder = false;
  Transponder transponder;
};

/// Room for the PDUs of one update.
struct EntityPdus {
  std::array<std::byte, kEntityStateMaxSize> espdu{};
  std::size_t espdu_size = 0;  ///< 0: no ESPDU this tick
  std::array<std::byte, kIffMaxSize> iff{};
  std::size_t iff_size = 0;  ///< 0: no IFF PDU this tick
  UpdateReason reason = UpdateReason::none;
};

class EntityUpdater {
 public:
  /// @param entity_number  1..65533, unique within site:application
  EntityUpdater(const DisSettings& settings, std::uint16_t entity_number, const EntityType& type,
                std::string_view marking);

  /// Changes take effect in the next ESPDU (and force one: receivers key models on them).
  void set_marking(std::string_view marking);
  void set_entity_type(const EntityType& type);

  /// The true state at time t_s [s] on the clock receivers extrapolate with (steady, real
  /// time); seconds_past_hour stamps the PDUs (UTC for absolute timestamps).
  void update(const EntityFrame& frame, double t_s, double seconds_past_hour, EntityPdus& out);
  /// The final ESPDU with the Deactivated bit (and the IFF PDU with the transponder off).
  /// Call it once or a few times (dis.md §3 recommends about 3) when the aircraft is removed or
  /// the server stops.
  void deactivate(const EntityFrame& frame, double t_s, double seconds_past_hour, EntityPdus& out);

  const DeadReckoningModel& model() const { return model_; }
  /// How much earlier than a full period the first heartbeat comes [s].
  double heartbeat_early_s() const { return heartbeat_early_s_; }
  EntityId entity_id() const { return pdu_.entity_id; }
  /// The true state in ECEF as the DR check sees it (for tests and tools).
  static KinematicState kinematics(const EntityFrame& frame);

 private:
  void fill_espdu(const KinematicState& k, std::uint32_t appearance);
  void emit_espdu(const KinematicState& k, std::uint32_t appearance, double t_s,
                  double seconds_past_hour, UpdateReason reason, EntityPdus& out);
  bool iff_changed() const;
  void emit_iff(bool heartbeat, bool changed, std::uint32_t timestamp, double t_s, EntityPdus& out);
  std::uint32_t next_timestamp(double seconds_past_hour);
  void fill_iff(const EntityFrame& frame, bool transponder_on);

  DisSettings settings_;
  double heartbeat_early_s_ = 0.0;
  EntityStatePdu pdu_;
  IffPdu iff_;
  DeadReckoningModel model_;
  bool identity_changed_ = false;
  bool iff_sent_ = false;
  double iff_sent_s_ = 0.0;
  double iff_early_s_ = 0.0;
  std::array<std::uint16_t, 6> iff_params_sent_{};
  std::uint8_t iff_mode_sent_ = 0, iff_modifier_sent_ = 0;
  std::uint32_t last_units_ = 0;
  bool stamped_ = false;
  std::uint16_t iff_event_ = 0;
};

}  // namespace tgf::dis
