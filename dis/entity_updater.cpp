#include "dis/entity_updater.h"

#include <cmath>

#include <Eigen/Dense>

namespace tgf::dis {

namespace {
Vec3f to_vec3f(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
Eigen::Vector3d to_eigen(const Vec3f& v) {
  return {v.x, v.y, v.z};
}
}  // namespace

double heartbeat_phase(std::uint16_t entity_number) {
  constexpr double kGoldenConjugate = 0.6180339887498949;  // (sqrt(5) - 1) / 2
  const double x = static_cast<double>(entity_number) * kGoldenConjugate;
  return x - std::floor(x);
}

EntityUpdater::EntityUpdater(const DisSettings& settings, std::uint16_t entity_number,
                             const EntityType& type, std::string_view marking)
    : settings_(settings),
      heartbeat_early_s_(heartbeat_phase(entity_number) * settings.thresholds.heartbeat_s) {
  pdu_.version = static_cast<std::uint8_t>(settings.version);
  pdu_.exercise_id = settings.exercise_id;
  pdu_.pdu_status = pdu_status::kLvcConstructive;
  pdu_.entity_id = EntityId{settings.site, settings.application, entity_number};
  pdu_.force_id = static_cast<std::uint8_t>(settings.force);
  pdu_.entity_type = type;
  pdu_.alt_entity_type = type;
  pdu_.dr_algorithm = static_cast<std::uint8_t>(settings.dr_algorithm);
  pdu_.set_marking(marking);
  iff_.version = pdu_.version;
  iff_.exercise_id = pdu_.exercise_id;
  iff_.pdu_status = pdu_status::kLvcConstructive;
  iff_.emitter = pdu_.entity_id;
}

void EntityUpdater::set_marking(std::string_view marking) {
  const auto before = pdu_.marking;
  pdu_.set_marking(marking);
  identity_changed_ = identity_changed_ || before != pdu_.marking;
}

void EntityUpdater::set_entity_type(const EntityType& type) {
  identity_changed_ = identity_changed_ || !(type == pdu_.entity_type);
  pdu_.entity_type = type;
  pdu_.alt_entity_type = type;
}

namespace {
// The ECEF state in two parts: what the DR check compares (position, attitude), and the rates
// only a sent ESPDU carries, so that an aircraft that sends nothing this tick skips them.
// One set of sines, cosines and radii for every conversion (bit-identical to the plain earth::
// forms; each aircraft comes through here every tick).
struct FramePoint {
  earth::PointTrig trig;
  Eigen::Matrix3d R_ned_to_ecef;
};

FramePoint frame_point(const EntityFrame& f, KinematicState& k) {
  FramePoint fp{earth::point_trig(f.position), {}};
  fp.R_ned_to_ecef = earth::R_ned_to_ecef(fp.trig);
  k.p_ecef_m = earth::forward(f.position, fp.trig);
  k.R_ecef_to_body =
      R_parent_to_child(f.has_attitude_trig ? f.attitude_trig : attitude_trig(f.attitude)) *
      fp.R_ned_to_ecef.transpose();
  return fp;
}

void frame_rates(const EntityFrame& f, const FramePoint& fp, KinematicState& k) {
  k.v_ecef_mps = fp.R_ned_to_ecef * f.v_ned_mps;
  // d/dt (R v) = R (a + w_t x v): w_t is the rotation of the NED frame as it is carried over
  // the ellipsoid (seed eq. 2.112), which bends a constant-altitude path in ECEF.
  const earth::GeodeticRates r =
      earth::geodetic_rates(f.position, fp.trig, f.v_ned_mps.x(), f.v_ned_mps.y());
  const Eigen::Vector3d w_transport(r.lon_rate_radps * fp.trig.cos_lat, -r.lat_rate_radps,
                                    -r.lon_rate_radps * fp.trig.sin_lat);
  k.a_ecef_mps2 = fp.R_ned_to_ecef * (f.a_ned_mps2 + w_transport.cross(f.v_ned_mps));
  k.w_body_radps = f.w_body_radps;
}
}  // namespace

KinematicState EntityUpdater::kinematics(const EntityFrame& f) {
  KinematicState k;
  frame_rates(f, frame_point(f, k), k);
  return k;
}

void EntityUpdater::fill_espdu(const KinematicState& k, std::uint32_t appearance) {
  pdu_.p_ecef_m = Vec3d{k.p_ecef_m.x(), k.p_ecef_m.y(), k.p_ecef_m.z()};
  pdu_.v_ecef_mps = to_vec3f(k.v_ecef_mps);
  const DisEuler e = dis_euler(k.R_ecef_to_body);
  pdu_.orientation_rad = to_vec3f(Eigen::Vector3d(e.psi_rad, e.theta_rad, e.phi_rad));
  pdu_.appearance = appearance;
  pdu_.dr_algorithm = static_cast<std::uint8_t>(settings_.dr_algorithm);
  const bool with_acceleration =
      settings_.dr_algorithm == DrAlgorithm::rvw || settings_.dr_algorithm == DrAlgorithm::fvw;
  pdu_.a_ecef_mps2 = with_acceleration ? to_vec3f(k.a_ecef_mps2) : Vec3f{};
  pdu_.w_body_radps = to_vec3f(k.w_body_radps);
}

std::uint32_t EntityUpdater::next_timestamp(double seconds_past_hour) {
  const std::uint32_t now = timestamp_units(seconds_past_hour);
  last_units_ = stamped_ ? next_units(last_units_, now) : now;
  stamped_ = true;
  return encode_timestamp_units(last_units_, settings_.time_reference);
}

void EntityUpdater::fill_iff(const EntityFrame& f, bool transponder_on) {
  Transponder x = f.transponder;
  x.on = x.on && transponder_on;
  apply_transponder(x, f.pressure_alt_m, iff_);
}

void EntityUpdater::emit_espdu(const KinematicState& k, std::uint32_t appearance, double t_s,
                               double seconds_past_hour, UpdateReason reason, EntityPdus& out) {
  fill_espdu(k, appearance);
  pdu_.timestamp = next_timestamp(seconds_past_hour);
  out.espdu_size = encode(pdu_, out.espdu);
  out.reason = reason;

  // The model starts from what the receivers decode: the float32 fields.
  KinematicState sent;
  sent.p_ecef_m = Eigen::Vector3d(pdu_.p_ecef_m.x, pdu_.p_ecef_m.y, pdu_.p_ecef_m.z);
  sent.v_ecef_mps = to_eigen(pdu_.v_ecef_mps);
  sent.a_ecef_mps2 = to_eigen(pdu_.a_ecef_mps2);
  sent.R_ecef_to_body = R_ecef_to_body(
      DisEuler{pdu_.orientation_rad.x, pdu_.orientation_rad.y, pdu_.orientation_rad.z});
  sent.w_body_radps = to_eigen(pdu_.w_body_radps);
  model_.reset(settings_.dr_algorithm, sent, appearance, t_s,
               reason == UpdateReason::first ? heartbeat_early_s_ : 0.0);
  identity_changed_ = false;
}

bool EntityUpdater::iff_changed() const {
  return !iff_sent_ || iff_.parameters != iff_params_sent_ || iff_.system_mode != iff_mode_sent_ ||
         iff_.modifier != iff_modifier_sent_;
}

void EntityUpdater::emit_iff(bool heartbeat, bool changed, std::uint32_t timestamp, double t_s,
                             EntityPdus& out) {
  iff_.change_options =
      static_cast<std::uint8_t>((changed && iff_sent_ ? iff::kChangeIndicator : 0) |
                                (heartbeat ? iff::kHeartbeatIndicator : 0));
  iff_.event = EntityId{settings_.site, settings_.application, ++iff_event_};
  iff_.timestamp = timestamp;
  out.iff_size = encode(iff_, out.iff);
  iff_early_s_ = iff_sent_ ? 0.0 : heartbeat_early_s_;
  iff_sent_ = true;
  iff_sent_s_ = t_s;
  iff_params_sent_ = iff_.parameters;
  iff_mode_sent_ = iff_.system_mode;
  iff_modifier_sent_ = iff_.modifier;
}

void EntityUpdater::update(const EntityFrame& f, double t_s, double seconds_past_hour,
                           EntityPdus& out) {
  out.espdu_size = 0;
  out.iff_size = 0;
  out.reason = UpdateReason::none;
  const std::uint32_t appearance = f.appearance.encode();
  KinematicState k;  // the check reads position and attitude; the rates follow if it sends
  const FramePoint fp = frame_point(f, k);
  UpdateReason reason = model_.check(k, appearance, t_s, settings_.thresholds);
  if (reason == UpdateReason::none && identity_changed_) reason = UpdateReason::appearance;
  if (reason != UpdateReason::none) frame_rates(f, fp, k);

  bool changed = false, iff_heartbeat = false;
  if (f.has_transponder) {
    fill_iff(f, true);
    changed = iff_changed();
    // Its own heartbeat: an ESPDU sent often for DR reasons never reaches its heartbeat.
    iff_heartbeat = iff_sent_ && t_s - iff_sent_s_ >= settings_.thresholds.heartbeat_s - iff_early_s_ - 1e-9;
  }
  if (reason != UpdateReason::none) {
    emit_espdu(k, appearance, t_s, seconds_past_hour, reason, out);
    const bool heartbeat =
        reason == UpdateReason::first || reason == UpdateReason::heartbeat || iff_heartbeat;
    if (f.has_transponder && (heartbeat || changed)) {
      emit_iff(heartbeat, changed, pdu_.timestamp, t_s, out);
    }
  } else if (changed || iff_heartbeat) {
    // Transponder change (or IFF heartbeat) alone: the IFF PDU without an ESPDU.
    emit_iff(iff_heartbeat, changed, next_timestamp(seconds_past_hour), t_s, out);
  }
}

void EntityUpdater::deactivate(const EntityFrame& f, double t_s, double seconds_past_hour,
                               EntityPdus& out) {
  out.espdu_size = 0;
  out.iff_size = 0;
  AirAppearance a = f.appearance;
  a.deactivated = true;
  emit_espdu(kinematics(f), a.encode(), t_s, seconds_past_hour, UpdateReason::final_, out);
  if (f.has_transponder) {
    fill_iff(f, false);
    emit_iff(true, iff_changed(), pdu_.timestamp, t_s, out);
  }
}

}  // namespace tgf::dis
