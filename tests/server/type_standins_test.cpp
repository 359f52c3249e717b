// The stand-in table: every entry names a type the open fleet flies and a designator it does not
// already model, with a reason; applied, the designator finds its stand-in.
#include "server/type_standins.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "core/error.h"
#include "tests/server/flight_support.h"

namespace tgf::server {
namespace {

TEST(TypeStandIns, ShippedTableIsConsistentWithTheFleet) {
  const auto table = load_type_standins(TGF_SOURCE_DIR "/config/type_standins.yaml");
  ASSERT_GE(table.size(), 40u);
  const auto fleet = test::shipped_fleet();
  std::set<std::string> seen;
  for (const TypeStandIn& s : table) {
    EXPECT_TRUE(seen.insert(s.type).second) << s.type << " twice";
    EXPECT_NE(fleet->find(s.as), nullptr) << s.type << " -> " << s.as;
    EXPECT_EQ(fleet->find(s.type), nullptr) << s.type << " already has a model";
    EXPECT_GT(s.reason.size(), 10u) << s.type;
  }
  perf::TypeCatalog catalog(*fleet);
  EXPECT_EQ(apply_type_standins(catalog, table), table.size() - 1);  // all but the "*" entry
  // Every other designator flies as BlueSky's default type, B744 (perfoap.py).
  ASSERT_NE(catalog.unknown_stand_in(), nullptr);
  EXPECT_EQ(catalog.unknown_stand_in()->code, "B744");
  EXPECT_EQ(catalog.find("ZZ99"), nullptr);  // find() itself still says unknown
  EXPECT_EQ(perf::TypeCatalog(*fleet).unknown_stand_in(), nullptr);  // refuse: no table
  ASSERT_NE(catalog.find("B747"), nullptr);
  EXPECT_EQ(catalog.find("B747")->code, "B744");
  EXPECT_EQ(catalog.find("md11")->code, "B77W");
  EXPECT_EQ(apply_type_standins(catalog, {{"A320", "B744", "a real model wins"}}), 0u);
  EXPECT_EQ(catalog.find("A320")->code, "A320");
}

TEST(TypeStandIns, MalformedTableNamesTheFile) {
  const std::string path = ::testing::TempDir() + "/standins_bad.yaml";
  std::ofstream(path) << "standins:\n  - {type: B747, as: B744}\n";
  try {
    load_type_standins(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("standins_bad.yaml:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tgf::server
