// BlueSky's argument forms rewritten into tgf's, each with the meaning BlueSky gives it
// (bluesky/tools/misc.py txt2lat/txt2hdg, bluesky/stack/argparser.py WptArg).
#include "server/bluesky_dialect.h"

#include <gtest/gtest.h>

namespace tgf::server {
namespace {

DialectResult tr(std::string_view text) {
  int n = 0;
  return translate_bluesky(text, n);
}

TEST(BlueSkyDialect, NumbersWithExponentsInNumericArgumentsOnly) {
  const DialectResult r = tr("CRE 1E5X A320 5.2e1 4.76E0 9e1 1.0e4 2.5e2");
  ASSERT_EQ(r.lines.size(), 1u);
  // The callsign keeps its 'E' (a name, not a number); its leading digit gets tgf's 'X'.
  EXPECT_EQ(r.lines[0], "CRE X1E5X,A320,52,4.76,90,10000,250");
}

// BlueSky's CRE acid,type,pos,hdg,alt,spd with pos a name (argparser.py PosArg).
TEST(BlueSkyDialect, CreAtNamedPositions) {
  EXPECT_EQ(tr("CRE KL1 A320 ARTIP 280 FL100 250").lines.at(0), "CRE KL1,A320,ARTIP,FL100,250,280");
  // '*' heading: left out, so the handler takes the runway's course (or 0).
  EXPECT_EQ(tr("CRE KL1 A320 EHAM/RW18L * 2000 180").lines.at(0), "CRE KL1,A320,EHAM/18L,2000,180,");
  // Airport and runway as two words, at 0 ft and 0 kt: tgf's runway form (parked).
  const DialectResult parked = tr("Cre KL204,E190, EHEH, RWY03, *,  0, 0");
  EXPECT_EQ(parked.lines.at(0), "CRE KL204,E190,EHEH/03");
  EXPECT_FALSE(parked.notes.empty());
  // '*' at a lat/lon is 0 (BlueSky's reference heading is unset there).
  EXPECT_EQ(tr("CRE KL1 A320 52 4 * FL100 250").lines.at(0), "CRE KL1,A320,52,4,0,FL100,250");
  // Speed 0 is 0 kt CAS in BlueSky (casormach: Mach only above 0.1): tgf's lowest CAS.
  const DialectResult zero = tr("CRE KL1 A320 52 4 90 FL100 0");
  EXPECT_EQ(zero.lines.at(0), "CRE KL1,A320,52,4,90,FL100,30");
  EXPECT_EQ(tr("CRE KL1 A320 52 4 90 FL300 0.78").lines.at(0), "CRE KL1,A320,52,4,90,FL300,0.78");
  EXPECT_EQ(tr("CRE KL1 * 52 4 90 FL100 250").lines.at(0), "CRE KL1,B744,52,4,90,FL100,250");
  // 20 is 20 kt CAS in BlueSky (Mach only below its threshold 2.0): tgf's lowest CAS too.
  EXPECT_EQ(tr("CRE KL1 A320 52 4 90 FL100 20").lines.at(0), "CRE KL1,A320,52,4,90,FL100,30");
  // 20 km (65616.8 ft) is above what tgf reads: its highest altitude, then the ceiling.
  EXPECT_EQ(tr("CRE KL1 A320 52 4 90 65616.797900262463 250").lines.at(0),
            "CRE KL1,A320,52,4,90,65000,250");
}

TEST(BlueSkyDialect, CallsignsOutsideTgfsRuleAreMapped) {
  EXPECT_EQ(bluesky_callsign("PH-OPN"), "PHOPN");
  EXPECT_EQ(bluesky_callsign("1AB"), "X1AB");
  EXPECT_EQ(bluesky_callsign("kl204"), "KL204");
  const std::string a = bluesky_callsign("B738H18RARTIP"), b = bluesky_callsign("B738H18RRIVER");
  EXPECT_EQ(a.size(), 8u);
  EXPECT_EQ(a.substr(0, 5), "B738H");
  EXPECT_NE(a, b);
  EXPECT_EQ(bluesky_callsign(a), a);  // a mapped name maps to itself
  EXPECT_EQ(tr("HDG PH-OPN 90").lines.at(0), "HDG PHOPN,90");
  EXPECT_EQ(tr("B738H18RARTIP ALT FL120").lines.at(0), "ALT " + a + ",FL120");
}

TEST(BlueSkyDialect, HeadingsWrapAndTrueSuffixIsDropped) {
  EXPECT_EQ(tr("HDG KL1 326.8T").lines.at(0), "HDG KL1,326.8");
  const DialectResult neg = tr("HDG KL1 -90");
  EXPECT_EQ(neg.lines.at(0), "HDG KL1,270");
  EXPECT_EQ(neg.notes.size(), 1u);
  EXPECT_EQ(tr("HDG KL1 450").lines.at(0), "HDG KL1,90");
}

TEST(BlueSkyDialect, DmsCoordinates) {
  // N52'35'06.44" = 52 + 35/60 + 6.44/3600 = 52.585122...; W004'30'00 = -4.5
  const DialectResult r = tr("DEFWPT X1 N52'35'06.44\" W004'30'00");
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_EQ(r.lines[0], "DEFWPT X1,52.585122222,-4.5");
}

TEST(BlueSkyDialect, AddwptForms) {
  int n = 0;
  const DialectResult ll = translate_bluesky("ADDWPT KL1 52.1,4.2 FL100 250", n);
  ASSERT_EQ(ll.lines.size(), 2u);
  EXPECT_EQ(ll.lines[0], "DEFWPT BSK1 52.1 4.2");
  EXPECT_EQ(ll.lines[1], "ADDWPT KL1,BSK1,FL100,250");
  EXPECT_EQ(n, 1);
  EXPECT_EQ(tr("ADDWPT KL1 LEMD RW18R").lines.at(0), "ADDWPT KL1,LEMD/18R");
  const DialectResult after = tr("ADDWPT KL1 SPY,,,EEL");
  EXPECT_EQ(after.lines.at(0), "ADDWPT KL1,SPY");
  EXPECT_EQ(after.notes.size(), 1u);
  const DialectResult typed = tr("DEFWPT X1 52 4 FIX");
  EXPECT_EQ(typed.lines.at(0), "DEFWPT X1,52,4");
}

TEST(BlueSkyDialect, WindLayersAndEmptyAltitude) {
  const DialectResult r = tr("WIND 52,4,,300,100");
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_EQ(r.lines[0], "WIND 52,4,*,300,100");
  const DialectResult two = tr("WIND 52 4 FL100 270 20 FL300 280 60");
  ASSERT_EQ(two.lines.size(), 2u);
  EXPECT_EQ(two.lines[1], "WIND 52,4,FL300,280,60");
  EXPECT_EQ(tr("WIND 52 4 270 20").lines.at(0), "WIND 52,4,*,270,20");
}

TEST(BlueSkyDialect, CallsignFirstSwapSparesBlueSkyVerbs) {
  const DialectResult a = tr("KL204 SWTOC ON");
  EXPECT_EQ(a.verb, "SWTOC");
  EXPECT_EQ(a.skip, SkipKind::traffic);
  EXPECT_EQ(tr("KL204 DEST EHAM").lines.at(0), "DEST KL204,EHAM");  // a tgf verb now
  const DialectResult b = tr("RMETHH SPD");
  EXPECT_EQ(b.verb, "RMETHH");
  EXPECT_EQ(b.skip, SkipKind::conflict_resolution);
  EXPECT_EQ(tr("KL204 HDG 90").lines.at(0), "HDG KL204,90");
  EXPECT_EQ(tr("ZOOM 2").skip, SkipKind::display);
  EXPECT_TRUE(tr("exit").quit);
  EXPECT_EQ(tr("HOLD").lines.at(0), "PAUSE");  // BlueSky's bare HOLD pauses
  EXPECT_EQ(tr("HOLD KL204 SPY 270").lines.at(0).substr(0, 5), "HOLD ");  // tgf's holding verb
  EXPECT_EQ(tr("KL204 HOLD SPY").lines.at(0).substr(0, 5), "HOLD ");
}

}  // namespace
}  // namespace tgf::server
