#include "server/entity_ids.h"

#include <string>

#include "core/error.h"

namespace tgf::server {

EntityIds::EntityIds(std::uint16_t first_application, std::uint32_t applications)
    : first_(first_application), applications_(applications) {
  if (first_application < 1 || applications < 1 ||
      std::uint32_t{first_application} + applications - 1 > kLastApplication) {
    throw Error("DIS applications " + std::to_string(first_application) + " to " +
                std::to_string(std::uint64_t{first_application} + applications - 1) +
                ": application IDs are 1..65534 and at least one is needed");
  }
}

EntityIds::Id EntityIds::id_of(std::uint32_t index) const {
  if (index == 0 || index > capacity()) return {};
  const std::uint32_t k = index - 1;
  return {static_cast<std::uint16_t>(first_ + k / kPerApplication),
          static_cast<std::uint16_t>(k % kPerApplication + 1)};
}

std::uint32_t EntityIds::index_of(std::uint16_t application, std::uint16_t number) const {
  if (application < first_ || application > last_application() || number < 1 ||
      number > kPerApplication)
    return 0;
  return static_cast<std::uint32_t>(application - first_) * kPerApplication + number;
}

}  // namespace tgf::server
