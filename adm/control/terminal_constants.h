#pragma once
/// Tuning numbers of the terminal phases: devices (flaps, gear, spoiler, wheel brakes), take-off
/// and landing.                                    Seed 5.2.2-5.2.3, 10.1, 12.11.
///
/// Tags as in control_constants.h: [doc] legible in the seed, [REC] reconstructed from the
/// damaged seed (digest section named), [PROPOSED] a tgf choice with its source.
/// Digests: spec/ch3-6-longitudinal.md ("L§") and spec/ch10-12-vertical-fte-validation.md
/// ("V§").

#include <array>

#include "core/units.h"

namespace tgf::control::terminal {

// --- flaps (seed 10.1.1, Tables 10.1/10.2; V§10.1.1) -----------------------------------------
/// Set speeds V_set,i = 1.3 V_stall,LD + dV_i for flaps0..4 (BADA CR, IC, TO, AP, LD). The seed's
/// increments are lost; these reproduce real MD-80 slat/flap placards at landing weight
/// (210/190/170/150 kt for 1.3 V_stall,LD = 130 kt) [PROPOSED V§10.1.1]. Index 0 is unused.
inline constexpr std::array<double, 5> kFlapSetIncJet_kt{0.0, 80.0, 60.0, 40.0, 20.0};
/// Pistons: flaps3 and flaps4 share their data [PROPOSED V§10.1.1].
inline constexpr std::array<double, 5> kFlapSetIncPiston_kt{0.0, 30.0, 15.0, 5.0, 5.0};
/// V_lim,i = V_set,i + this: jets and turboprops [doc 10.1.1], pistons [REC, printed "0 knots"].
inline constexpr double kFlapLimitIncJet_kt = 30.0;
inline constexpr double kFlapLimitIncPiston_kt = 20.0;
/// The coefficient of V_stall,LD in the set speeds [doc Tables 10.1/10.2].
inline constexpr double kFlapSetStallFactor = 1.3;
/// En route (no approach or departure sequence) a configuration is selected for a commanded
/// speed below the minimum speed of the one before it (so a commanded 180 kt is flyable); it
/// retracts when the command is this far above the minimum speed of the lesser configuration,
/// which keeps a command at a boundary from cycling the flaps [PROPOSED].
inline constexpr double kFlapRetractMargin_mps = units::kt_to_mps(5.0);

// --- landing gear (seed 10.1.5; V§10.1.5, L§15.16) -------------------------------------------
/// Gear limit speed V_LE when the type file has none [PROPOSED V§10.1.5]: jets, turboprops,
/// pistons (retractable).
inline constexpr double kGearLimitJet_kt = 270.0;
inline constexpr double kGearLimitTurboprop_kt = 180.0;
inline constexpr double kGearLimitPiston_kt = 140.0;
/// Gear up on take-off at this height above the runway [doc 10.1.5; digest §15 resolves the
/// conflict with 5.2.3 in favour of 400 ft].
inline constexpr double kGearUpHeight_m = units::ft_to_m(400.0);

}  // namespace tgf::control::terminal

namespace tgf::control::terminal {

// --- take-off (seed 5.2.2 Regions 12-14, 10.1.2, 12.11.1; L§8.1-8.3, V§10.A) -----------------
// Take-off thrust coefficient C_T,TO of (5.47): not in the seed (the digest proposes 1.0, L§8.1);
// tgf takes BADA's maximum take-off thrust coefficient C_th,TO = 1.2 x maximum climb thrust
// (BADA GPF, perf::GlobalParams::c_th_to), which puts the ground rolls inside the published
// field lengths (tests/adm/takeoff_test.cpp).
/// dV_R: rotation starts this far below V_R [REC L§8.1, printed "0 knots"].
inline constexpr double kRotationLead_mps = units::kt_to_mps(20.0);
/// Rolling friction coefficient of the wheels on a dry paved runway, brakes off: 0.02-0.03
/// (Raymer, Aircraft Design: A Conceptual Approach, 6th ed., Table 17.1: 0.03 dry concrete /
/// asphalt) [PROPOSED].
inline constexpr double kRollingFriction = 0.03;
/// Region 14 holds V_R + this, not V_R (seed 5.2.2; the MD-80 of 12.11.1 settles "near V_R",
/// within the digest's +-10 kt, AT-12-26): the all-engines climb-out speed of airline practice
/// is V2 + 10 kt, V2 a few knots above V_R (CS 25.107) [PROPOSED].
inline constexpr double kInitialClimbSpeedIncrement_mps = units::kt_to_mps(10.0);
/// ... reached from V_R at this rate [PROPOSED: about the acceleration the fleet's take-off
/// thrust leaves while it climbs at V_R].
inline constexpr double kInitialClimbSpeedRamp_mps2 = units::kt_to_mps(1.0);
/// Manoeuvre height: take-off thrust and flaps, Region 14, end here [doc 5.2.2, 400 ft AGL].
inline constexpr double kInitialClimbHeight_m = units::ft_to_m(400.0);
/// After the gear is up the available thrust is limited to this share of maximum until the
/// flaps are clean [doc V§10.A.4, 12.11.1 "90 %"]. The maximum is the take-off thrust the
/// aircraft climbed on (C_th,TO x maximum climb thrust): 90 % of maximum climb thrust would cut
/// 25 % at 400 ft, in the steep initial climb, and the speed would sag below V_R while the C_L
/// law pitches down (issue 10) [reading of "maximum", PROPOSED].
inline constexpr double kClimbOutThrustShare = 0.90;
/// Default initial cleared altitude above the runway [doc 5.2.2 "cruise at 6000 ft"; taken above
/// the runway so a high airport still climbs away, PROPOSED].
inline constexpr double kDefaultClearedHeight_m = units::ft_to_m(6000.0);

}  // namespace tgf::control::terminal

namespace tgf::control::terminal {

// --- approach and landing (seed 5.2.3 Regions 9-11, 10.1.4, 10.1.6, 12.11.2; L§8.4) ---------
/// Glide-slope angle and threshold crossing height when the runway gives none [PROPOSED: the
/// ICAO Annex 10 / Doc 8168 standard ILS, 3 deg and 50 ft].
inline constexpr double kDefaultGlideSlope_rad = units::deg_to_rad(3.0);
inline constexpr double kDefaultTch_m = units::ft_to_m(50.0);
/// Region 10 starts this high above the runway [doc 5.2.3]; tgf starts the seed's law at most
/// this high, lower where the touchdown aim asks (control::flare_height_m).
inline constexpr double kFlareHeight_m = units::ft_to_m(100.0);
/// Flare law h_dot_d = c2 H^2 - c1 H - c0 [ft/s, H in ft]: tangent to the 3 deg slope at 100 ft,
/// 1 ft/s at touchdown [REC L§8.4, the printed equation is garbled].
inline constexpr double kFlareC2_per_ft_s = 0.001;
inline constexpr double kFlareC1_per_s = 0.2;
inline constexpr double kFlareC0_ft_s = 1.0;
/// The flare aims the wheels at this distance past the threshold: the aiming point marking of
/// ICAO Annex 14 Vol I 5.2.5 begins 400 m past the threshold (runways of 2,400 m and more) and
/// is 45-60 m long; the touchdown zone extends to 900 m (5.2.6) [PROPOSED: its middle].
inline constexpr double kTouchdownAim_m = 430.0;
/// The flare floats at least this far past the point where the glide path meets the runway
/// (a high TCH puts that point near or past the aim) [PROPOSED].
inline constexpr double kMinFlareFloat_m = 100.0;
/// The flare starts no lower than this [PROPOSED: the FAA Airplane Flying Handbook,
/// FAA-H-8083-3, starts a light airplane's round-out 10-20 ft above the runway].
inline constexpr double kMinFlareHeight_m = units::ft_to_m(15.0);
/// The flare law is evaluated at the height this far ahead along the present altitude rate
/// (the C_L law's response time on the open fleet; a pilot flares on the closing rate, not on
/// the height alone) [PROPOSED, tuned so the touchdown sink stays below 3 ft/s].
inline constexpr double kFlareLead_s = 1.0;
/// The touchdown rate c0 of the flare law as tgf flies it: 2 ft/s, not the seed's 1 ft/s. With
/// 1 ft/s the C_L law levels the jets of the open fleet a few feet up and they float 300-500 m
/// (touchdowns at 0.1 ft/s, 700-1,000 m past the threshold); with 2 ft/s they touch down at
/// 0.8-2 ft/s near the aiming point, inside the seed's 3 ft/s (L§ item 38) [PROPOSED, tuned].
inline constexpr double kFlareTouchdownRate_mps = units::ft_to_m(2.0);
/// Region 11 ends (the aircraft leaves the simulation) at V_IAS <= V_LD - this [REC L§8.4,
/// printed "0 knots below"].
inline constexpr double kRolloutEndMargin_mps = units::kt_to_mps(20.0);
/// Wheel braking D_brake = this x W from touchdown [doc 10.1.6, the document's proposal].
inline constexpr double kBrakeWeightShare = 0.3;
/// The localizer is established (the glide slope may be captured) within half of the full-scale
/// deflection of a standard localizer, +-2.5 deg (ICAO Annex 10 Vol I 3.1.3.7, course sector
/// width 210 m at the threshold ~ +-2.5 deg at 10,000 ft of runway) seen from the antenna, and
/// the heading within kLocalizerHeadingWindow of the course [PROPOSED].
inline constexpr double kLocalizerEstablished_rad = units::deg_to_rad(1.25);
inline constexpr double kLocalizerHeadingWindow_rad = units::deg_to_rad(30.0);
/// Glide-slope coverage: 10 NM from the antenna (ICAO Annex 10 Vol I 3.1.5.3.1) [PROPOSED]; an
/// aircraft above the slope captures it only inside it.
inline constexpr double kGlideSlopeRange_m = units::nm_to_m(10.0);
/// Gear down once past the outer marker (10.1.5 [doc]); the marker sits 3.9 NM (7.2 km) before
/// the threshold (ICAO Annex 10 Vol I 3.1.7.6.2) [PROPOSED].
inline constexpr double kOuterMarker_m = units::nm_to_m(3.9);
/// A speed commanded on the glide slope holds down to this height, where the approach schedule
/// takes over for a stabilised approach (Flight Safety Foundation ALAR briefing note 7.1: stable
/// by 1,000 ft in IMC) [PROPOSED].
inline constexpr double kStabilisedHeight_m = units::ft_to_m(1000.0);
/// The desired speed on the glide slope moves toward the schedule at this rate [PROPOSED: the
/// 1 kt/s deceleration of a 3 deg approach with approach flaps, about the idle deceleration the
/// fleet's polars give on the slope].
inline constexpr double kApproachSpeedRamp_mps2 = units::kt_to_mps(1.0);
/// Below this height on the glide slope the aircraft configures for landing at the flap limit
/// speeds (gear and landing flaps set before the 1,000 ft stabilised-approach gate of seed
/// 12.11.2 / digest AT-12-27) [PROPOSED].
inline constexpr double kLandingGateHeight_m = units::ft_to_m(1500.0);
/// The approach flies at least this far below the limit speed V_lim of the configuration it
/// flies, and takes the next setting only this far below its V_lim (Tables 10.1/10.2), so the
/// speed law's overshoot stays under the placard [PROPOSED].
inline constexpr double kLimitSpeedMargin_mps = units::kt_to_mps(5.0);
/// On the approach one flap step follows another no sooner than this (the flaps of a jet take
/// 10-20 s per setting; a step per update would be a configuration jump) [PROPOSED].
inline constexpr double kFlapStepInterval_s = 8.0;
/// The glide slope is captured from below this long before the aircraft reaches it (the
/// descent at V_G tan(gamma_GS) takes a few seconds to establish) [PROPOSED].
inline constexpr double kGlideSlopeCaptureLead_s = 3.0;
/// Region 10 "has higher control sensitivity" [doc 5.2.3]; how much higher is lost: the flare
/// counts its altitude-rate error this many times in the C_L law [PROPOSED, tuned on the open
/// fleet for a touchdown below 3 ft/s].
inline constexpr double kFlareGainFactor = 2.5;
/// Default missed-approach altitude above the runway [doc issue 10; a typical published missed
/// approach altitude, e.g. KJFK ILS 22R: climb to 3,000 ft] [PROPOSED].
inline constexpr double kMissedApproachHeight_m = units::ft_to_m(3000.0);

}  // namespace tgf::control::terminal
