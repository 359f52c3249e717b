#pragma once
/// EntityIds: the DIS entity IDs the simulation hands out, over several application IDs so that
/// more than one application's 65,533 entities can fly (issue 12 target 4).
///                                       dis.md §2 (Entity ID: site, application, entity 1..65533)
///
/// The applications are `first_application .. first_application + applications - 1`. Every
/// flight has an entity index 1..capacity(); index i is application first + (i-1) / 65533,
/// entity number (i-1) % 65533 + 1: the applications fill one after the other, so the first
/// 65,533 entities keep the IDs a one-application run gives them, and each application's
/// entity numbers are consecutive from 1, which is what spreads their heartbeat phases evenly
/// over the period (dis/entity_updater.h heartbeat_phase; a round-robin split would give every
/// application the same phases and multiply the unevenness by the number of applications).
/// Proven by tests/server/entity_ids_test.cpp.

#include <cstddef>
#include <cstdint>

namespace tgf::server {

class EntityIds {
 public:
  /// Entity numbers 1..65533 of one application (0, 65534 and 65535 are reserved).
  static constexpr std::uint32_t kPerApplication = 65533;
  /// The highest application ID (65535 is ALL_APPLIC, 0 NO_APPLIC).
  static constexpr std::uint32_t kLastApplication = 65534;

  struct Id {
    std::uint16_t application = 0;
    std::uint16_t number = 0;  ///< 0: none
  };

  /// One application, 1. Throws tgf::Error unless 1 <= first and first + applications - 1 <=
  /// 65534.
  EntityIds() = default;
  EntityIds(std::uint16_t first_application, std::uint32_t applications);

  std::uint16_t first_application() const { return first_; }
  std::uint16_t last_application() const {
    return static_cast<std::uint16_t>(first_ + applications_ - 1);
  }
  std::uint32_t applications() const { return applications_; }
  /// How many entities fit: applications x 65,533.
  std::size_t capacity() const { return std::size_t{applications_} * kPerApplication; }

  /// The ID of entity index 1..capacity() (index 0 or past capacity: number 0).
  Id id_of(std::uint32_t index) const;
  /// The index of an ID, 0 when the ID is not one of ours.
  std::uint32_t index_of(std::uint16_t application, std::uint16_t number) const;

 private:
  std::uint16_t first_ = 1;
  std::uint32_t applications_ = 1;
};

}  // namespace tgf::server
