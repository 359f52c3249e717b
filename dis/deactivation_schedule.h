#pragma once
/// When to send each copy of the final (deactivated) ESPDU of many entities, so that stopping a
/// large exercise does not put every copy into one burst that overflows receivers' socket
/// buffers (issue 13: 1,015 of 1,586 deactivations heard at a default 212,992-byte receiver).
///                                                            dis.md §3 (final PDU, ~3 copies).
///
/// Copy-major order: copy 0 of every entity, then copy 1 of every entity, ..., so two copies of
/// one entity are a whole round apart and a loss burst does not take them all. Sends are evenly
/// spaced at rate_per_s (each send is one entity's ESPDU and its IFF PDU). Used by
/// server/dis_output.cpp (DisOutput::deactivate_all) at the end of a run.
/// Proven by tests/dis/deactivation_schedule_test.cpp.

#include <cstddef>

namespace tgf::dis {

/// [PROPOSED] 4,000 entity sends per second: ten times the heartbeat rate of 2,000 aircraft
/// (2,000 / 5 s = 400 ESPDUs/s), so 2,000 aircraft x 3 copies take 1.5 s; at 144 + 96 bytes a
/// send that is under 1 MB/s, which a receiver draining its socket keeps up with.
inline constexpr double kDeactivationRatePerS = 4000.0;

class DeactivationSchedule {
 public:
  /// @param entities  how many entities leave;  @param copies  copies of each final PDU (>= 1)
  /// @param rate_per_s  entity sends per second (> 0)
  DeactivationSchedule(std::size_t entities, int copies,
                       double rate_per_s = kDeactivationRatePerS);

  /// Sends in all: entities x copies.
  std::size_t size() const { return entities_ * copies_; }
  /// Which entity (index 0..entities-1) send k is for, and which copy (0..copies-1).
  std::size_t entity(std::size_t k) const { return entities_ ? k % entities_ : 0; }
  int copy(std::size_t k) const { return entities_ ? static_cast<int>(k / entities_) : 0; }
  /// When send k is due, seconds after the first.
  double at_s(std::size_t k) const { return static_cast<double>(k) / rate_per_s_; }
  /// From the first send to the last.
  double duration_s() const { return size() ? at_s(size() - 1) : 0.0; }

 private:
  std::size_t entities_;
  std::size_t copies_;
  double rate_per_s_;
};

}  // namespace tgf::dis
