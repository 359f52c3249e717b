# ICAO designators (and BlueSky's own type names) the open fleet (config/aircraft) has no model
# for, each flown with the nearest open type of its class. Read by tgf-server at start-up
# (server/type_standins.h); a designator that a fleet file or BADA already names is left alone.
# Every stand-in is an approximation: the aircraft flies the stand-in's performance, not its
# own. Masses are maximum take-off masses from the manufacturers' published airport planning
# documents (rounded).
standins:
  # Every other designator, in a BlueSky .scn loaded without --strict: BlueSky's own rule
  # (bluesky/traffic/performance/openap/perfoap.py and legacy/perfbs.py fly an unknown type with
  # B744 performance), with a warning at each CRE. The control socket and YAML still refuse it.
  - {type: "*", as: B744, reason: "any type without a model or stand-in: BlueSky's rule, B744 performance"}
  - {type: B747, as: B744, reason: "BlueSky's generic 747 name; the 747-400 is the family's most built series"}
  - {type: B74F, as: B744, reason: "747-400 freighter: the 747-400 airframe"}
  - {type: B74S, as: B744, reason: "747SP: shortened 747, flown with the 747-400 (heavier by ~30%)"}
  - {type: EA34, as: B744, reason: "BlueSky's A340 name: four-engine widebody, 275-380 t; nearest four-engine type"}
  - {type: A343, as: B744, reason: "A340-300: four-engine widebody (275 t); nearest four-engine type"}
  - {type: A346, as: B744, reason: "A340-600: four-engine widebody (380 t); nearest four-engine type"}
  - {type: B757, as: B738, reason: "BlueSky's 757 name: twin-jet narrowbody (116 t); nearest narrowbody, lighter"}
  - {type: B752, as: B738, reason: "757-200: twin-jet narrowbody (116 t); nearest narrowbody, lighter"}
  - {type: B753, as: B738, reason: "757-300: twin-jet narrowbody (124 t); nearest narrowbody, lighter"}
  - {type: B767, as: B77W, reason: "BlueSky's 767 name: twin-jet widebody (187 t); nearest twin widebody, heavier"}
  - {type: B762, as: B77W, reason: "767-200: twin-jet widebody (179 t); nearest twin widebody, heavier"}
  - {type: B763, as: B77W, reason: "767-300: twin-jet widebody (187 t); nearest twin widebody, heavier"}
  - {type: B764, as: B77W, reason: "767-400ER: twin-jet widebody (204 t); nearest twin widebody, heavier"}
  - {type: B788, as: B77W, reason: "787-8: twin-jet widebody (228 t); nearest twin widebody"}
  - {type: B789, as: B77W, reason: "787-9: twin-jet widebody (254 t); nearest twin widebody"}
  - {type: A332, as: B77W, reason: "A330-200: twin-jet widebody (242 t); nearest twin widebody"}
  - {type: A333, as: B77W, reason: "A330-300: twin-jet widebody (242 t); nearest twin widebody"}
  - {type: EA33, as: B77W, reason: "BlueSky's A330 name: twin-jet widebody; nearest twin widebody"}
  - {type: A359, as: B77W, reason: "A350-900: twin-jet widebody (280 t); nearest twin widebody"}
  - {type: EA30, as: B77W, reason: "BlueSky's A300 name: twin-jet widebody (171 t); nearest twin widebody, heavier"}
  - {type: EA31, as: B77W, reason: "BlueSky's A310 name: twin-jet widebody (164 t); nearest twin widebody, heavier"}
  - {type: MD11, as: B77W, reason: "MD-11: trijet widebody (286 t); nearest widebody by mass"}
  - {type: DC10, as: B77W, reason: "DC-10: trijet widebody (263 t); nearest widebody by mass"}
  - {type: EA32, as: A320, reason: "BlueSky's A320 name"}
  - {type: B73V, as: B738, reason: "BlueSky's 737-700 name: 737 family"}
  - {type: B73S, as: B738, reason: "BlueSky's 737 (classic) name: 737 family"}
  - {type: MD80, as: MD82, reason: "BlueSky's MD-80 series name"}
  - {type: DC9_, as: MD82, reason: "BlueSky's DC-9 name: the MD-80 is a stretched DC-9"}
  - {type: B712, as: MD82, reason: "717-200 (MD-95): DC-9 derivative, lighter (55 t vs 67 t)"}
  - {type: E190, as: E75L, reason: "E190: same E-jet family, larger (52 t vs 40 t)"}
  - {type: E195, as: E75L, reason: "E195: same E-jet family, larger"}
  - {type: FK10, as: E75L, reason: "BlueSky's Fokker 100 name: twin-jet regional (43 t)"}
  - {type: F100, as: E75L, reason: "Fokker 100: twin-jet regional (43 t)"}
  - {type: FK70, as: E75L, reason: "BlueSky's Fokker 70 name: twin-jet regional (40 t)"}
  - {type: F70, as: E75L, reason: "Fokker 70: twin-jet regional (40 t)"}
  - {type: BA46, as: E75L, reason: "BAe 146: four-engine regional jet (42 t); nearest regional jet by mass"}
  - {type: FK28, as: CRJ9, reason: "BlueSky's Fokker F28 name: twin-jet regional (33 t); nearest, heavier"}
  - {type: FK50, as: AT72, reason: "BlueSky's Fokker 50 name: twin turboprop (21 t); nearest twin turboprop"}
  - {type: F50, as: AT72, reason: "Fokker 50: twin turboprop (21 t)"}
  - {type: F27, as: AT72, reason: "Fokker F27: twin turboprop (20 t)"}
  - {type: AT42, as: AT72, reason: "ATR 42: same family, smaller (18 t vs 23 t)"}
  - {type: AT43, as: AT72, reason: "ATR 42-300: same family, smaller"}
  - {type: AT45, as: AT72, reason: "ATR 42-500: same family, smaller"}
  - {type: SF34, as: AT72, reason: "Saab 340: twin turboprop (13 t); nearest twin turboprop, heavier"}
  - {type: D228, as: AT72, reason: "Dornier 228: twin turboprop commuter (6 t); only twin turboprop class in the fleet"}
  - {type: C55B, as: C550, reason: "Citation Bravo: Citation II derivative"}
  - {type: C56X, as: C550, reason: "Citation Excel: business jet, nearest business jet"}
  - {type: C510, as: C550, reason: "Citation Mustang: very light jet, nearest business jet"}
  - {type: C680, as: C550, reason: "Citation Sovereign: business jet, nearest business jet"}
  - {type: E50P, as: C550, reason: "Phenom 100: very light jet, nearest business jet"}
  - {type: G280, as: C550, reason: "Gulfstream G280: business jet, nearest business jet"}
  - {type: GALX, as: C550, reason: "Gulfstream G200 (Galaxy): business jet, nearest business jet"}
  - {type: P28R, as: C172, reason: "Piper Arrow: single-engine piston, nearest light single"}
  - {type: DR40, as: C172, reason: "Robin DR400: single-engine piston, nearest light single"}
  - {type: TB20, as: C172, reason: "Socata TB20: single-engine piston, nearest light single"}
  - {type: M20P, as: C172, reason: "Mooney M20: single-engine piston, nearest light single"}
  - {type: DA42, as: C172, reason: "Diamond DA42: light twin piston, nearest light type"}
  - {type: M600, as: C172, reason: "Piper M600: single turboprop (2.7 t), nearest light single (slower)"}
  - {type: P06T, as: C172, reason: "Tecnam P2006T: light twin piston, nearest light type"}
  # Designators of BlueSky's stock scenarios that had no entry (they flew as "*", B744): each
  # with the nearest open type of its class (engine type and count, size).
  - {type: TAMP, as: C172, reason: "Socata TB-9 Tampico: single-engine piston, nearest light single"}
  - {type: PC12, as: C172, reason: "Pilatus PC-12: single turboprop (4.7 t), nearest light single (slower)"}
  - {type: A139, as: C172, reason: "AW139 helicopter (6.8 t): the open fleet has no rotorcraft; the light single flies a similar speed (no hover)"}
  - {type: EC35, as: C172, reason: "EC135 helicopter (2.9 t): no rotorcraft in the open fleet; nearest light type by speed (no hover)"}
  - {type: EC55, as: C172, reason: "EC155 helicopter (4.9 t): no rotorcraft in the open fleet; nearest light type by speed (no hover)"}
  - {type: EC75, as: C172, reason: "EC175 helicopter (7.5 t): no rotorcraft in the open fleet; nearest light type by speed (no hover)"}
  - {type: B105, as: C172, reason: "Bo 105 helicopter (2.5 t): no rotorcraft in the open fleet; nearest light type by speed (no hover)"}
  - {type: F16, as: C550, reason: "F-16 fighter (19 t): no military model; the business jet is the nearest small jet (far slower)"}
