#include "server/dis_output.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "adm/atmosphere.h"
#include "adm/dynamics/derived_state.h"
#include "core/units.h"

namespace tgf::server {
namespace {
// Room per flight in a worker's PDU buffer: one ESPDU and one IFF PDU per tick at most.
constexpr std::size_t kBytesPerFlight = dis::kEntityStateMaxSize + dis::kIffMaxSize;
// Spare room for the chunk a worker may be part-way through (simulation.cpp's kChunk).
constexpr std::size_t kSpareFlights = 64;
// Send errors are counted every time but logged at most once per this many seconds.
constexpr double kErrorLogPeriod_s = 1.0;
// Landing lights are shown below this altitude [ft].
constexpr double kLandingLightsBelow_ft = 10000.0;
// How many times the final, deactivated ESPDU of an aircraft is sent.
constexpr int kDeactivateRepeats = 3;
}  // namespace

dis::EntityFrame frame_of(const Flight& f, const dynamics::Environment& env,
                          const FrameContext& ctx) {
  const auto& ac = f.aircraft;
  const auto& x = ac.state();
  const auto& type = ac.model().type();
  const dynamics::Controls u = ac.last_controls();
  // Only the motion terms: the airspeeds, fuel flow and ECEF terms of derive() are not needed.
  const auto d = dynamics::derive_motion(type, env, u, x);
  // Receivers dead-reckon on their own (wall) clock. At a pace of k simulated seconds per wall
  // second the aircraft moves k times faster in their time, so the rates on the wire are scaled
  // by k (accelerations by k^2): their extrapolation then follows the aircraft on the scope.
  const double k = ctx.rate_scale;
  dis::EntityFrame frame;
  frame.position = x.position;
  // The model flies pressure altitude; the ESPDU carries the geometric height (above the
  // ellipsoid, taken as mean sea level) on the day's ISA offset, from the aircraft's altimeter
  // datum (its wheels on the runway sit at the elevation; adm/altimeter_datum.h).
  frame.position.h_m =
      atmosphere::geometric_height_m(x.position.h_m, env.dT_K, ac.altimeter_datum_m());
  frame.v_ned_mps = k * d.v_ned_mps;
  // Linear acceleration for the second-order DR algorithms: the turn's centripetal term
  // (track rate times ground speed, to the right of the track) is the dominant one.
  const double across = k * k * d.turn_rate_radps * d.ground_speed_mps;
  frame.a_ned_mps2 =
      Eigen::Vector3d(-std::sin(d.track_rad) * across, std::cos(d.track_rad) * across, 0.0);
  // Pitch for display: the flight path plus the angle of attack (seed 2.57, digest ch2 4.2),
  // resolved through the bank; the 4-DOF model itself has theta = gamma.
  double alpha = (u.cl - type.cl0_display) / type.cla_display;
  // On the runway the fuselage is on its wheels: level in the roll (C_L = 0 would show the
  // zero-lift attitude, nose down), nose up from the rotation on.
  if (ac.on_ground()) alpha = std::max(0.0, alpha);
  frame.attitude = {x.psi_rad, x.gamma_rad + alpha * d.cos_phi, x.phi_rad};
  // derive_motion took psi's and phi's sines: only the pitch's are new.
  frame.has_attitude_trig = true;
  frame.attitude_trig = {d.sin_psi, d.cos_psi, std::sin(frame.attitude.pitch_rad),
                         std::cos(frame.attitude.pitch_rad), d.sin_phi, d.cos_phi};
  // Body rates of a coordinated turn: yaw rate resolved through the bank, plus the roll rate.
  frame.w_body_radps =
      k * Eigen::Vector3d(x.p_radps, d.turn_rate_radps * d.sin_phi, d.turn_rate_radps * d.cos_phi);
  frame.appearance.frozen = ctx.frozen;
  frame.appearance.landing_gear_extended = u.gear_down;  // the gear flown in the last step
  frame.appearance.weight_on_wheels = ac.on_ground();
  // Airline practice: landing lights on below 10,000 ft ([PROPOSED]; no seed rule).
  frame.appearance.landing_lights = x.position.h_m < units::ft_to_m(kLandingLightsBelow_ft);
  frame.pressure_alt_m = x.position.h_m;
  frame.has_transponder = ac.model().type().transponder;
  frame.transponder = f.transponder;
  frame.transponder.ident = f.ident_until_s > ctx.sim_time_s;
  return frame;
}

DisOutput::DisOutput(const DisOutputConfig& config, unsigned workers) : buffers_(workers) {
  if (!config.enabled) return;
  publisher_ = std::make_unique<dis::UdpPublisher>(
      config.udp, [this](const boost::system::error_code& ec) {
        ++send_errors_;
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_error_log_).count() >= kErrorLogPeriod_s) {
          spdlog::warn("DIS send failed: {} ({} send errors so far)", ec.message(), send_errors_);
          last_error_log_ = now;
        }
      });
  if (!config.record_path.empty()) {
    recorder_ = std::make_unique<dis::PcapWriter>(config.record_path);
    publisher_->record_to(recorder_.get());
  }
}

DisOutput::~DisOutput() = default;

void DisOutput::reserve(std::size_t flights) {
  // Any worker may take any chunk, so each buffer can hold a tick's PDUs for every flight.
  for (auto& buf : buffers_) {
    if (buf.pdus.capacity() < 2 * flights) {
      buf.pdus.reserve(2 * flights + 2 * kSpareFlights);
      buf.bytes.reserve((flights + kSpareFlights) * kBytesPerFlight);
    }
  }
}

void DisOutput::encode(unsigned worker, Flight& f, const dynamics::Environment& env,
                       const FrameContext& ctx, double t, double past_hour_s) {
  if (!publisher_) return;
  WorkerBuffer& buf = buffers_[worker];
  f.dis.update(frame_of(f, env, ctx), t, past_hour_s, buf.scratch);
  for (auto [data, size] : {std::pair{buf.scratch.espdu.data(), buf.scratch.espdu_size},
                            std::pair{buf.scratch.iff.data(), buf.scratch.iff_size}}) {
    if (size == 0) continue;
    const std::size_t at = buf.bytes.size();
    buf.bytes.insert(buf.bytes.end(), data, data + size);  // capacity reserved: no allocation
    buf.pdus.emplace_back(at, size);
  }
}

TrafficDelta DisOutput::send() {
  if (!publisher_) return {};
  const auto before = publisher_->counters();
  for (auto& buf : buffers_) {
    for (auto [at, size] : buf.pdus) publisher_->publish({buf.bytes.data() + at, size});
    buf.bytes.clear();
    buf.pdus.clear();
  }
  for (auto& p : pending_) {  // one more copy of each final PDU per tick
    publish(p.pdus);
    --p.copies_left;
  }
  std::erase_if(pending_, [](const PendingDeactivation& p) { return p.copies_left <= 0; });
  publisher_->flush();
  const auto& after = publisher_->counters();
  return {after.pdus - before.pdus, after.bytes - before.bytes,
          after.send_errors - before.send_errors};
}

void DisOutput::publish(const dis::EntityPdus& pdus) {
  if (pdus.espdu_size) publisher_->publish({pdus.espdu.data(), pdus.espdu_size});
  if (pdus.iff_size) publisher_->publish({pdus.iff.data(), pdus.iff_size});
}

void DisOutput::deactivate(Flight& f, const dynamics::Environment& env, const FrameContext& ctx,
                           double t, double past_hour_s) {
  if (!publisher_) return;
  // dis.md 3: the final PDU is sent a few times, since UDP may lose one; the copies go out one
  // per tick, so a loss burst does not take them all.
  PendingDeactivation p;
  p.copies_left = kDeactivateRepeats - 1;
  f.dis.deactivate(frame_of(f, env, ctx), t, past_hour_s, p.pdus);
  publish(p.pdus);
  publisher_->flush();
  if (p.copies_left > 0) pending_.push_back(p);
}

void DisOutput::deactivate_all(const std::vector<std::unique_ptr<Flight>>& flights,
                               const dynamics::Environment& env, const FrameContext& ctx,
                               double t, double past_hour_s, double rate_per_s) {
  if (!publisher_) return;
  for (const auto& p : pending_)
    for (int i = 0; i < p.copies_left; ++i) publish(p.pdus);
  pending_.clear();
  publisher_->flush();
  std::vector<dis::EntityPdus> finals(flights.size());
  for (std::size_t i = 0; i < flights.size(); ++i)
    flights[i]->dis.deactivate(frame_of(*flights[i], env, ctx), t, past_hour_s, finals[i]);
  const dis::DeactivationSchedule plan(flights.size(), kDeactivateRepeats, rate_per_s);
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto due = [&](std::size_t k) {
    return start + std::chrono::duration_cast<Clock::duration>(
                       std::chrono::duration<double>(plan.at_s(k)));
  };
  for (std::size_t k = 0; k < plan.size();) {
    std::this_thread::sleep_until(due(k));
    for (const auto now = Clock::now(); k < plan.size() && due(k) <= now; ++k)
      publish(finals[plan.entity(k)]);
    publisher_->flush();  // what is due goes out now, bundled as the settings say
  }
}

std::size_t DisOutput::pending_deactivations() const {
  std::size_t n = 0;
  for (const auto& p : pending_) n += static_cast<std::size_t>(p.copies_left);
  return n;
}

const dis::PublisherCounters* DisOutput::counters() const {
  return publisher_ ? &publisher_->counters() : nullptr;
}

}  // namespace tgf::server
