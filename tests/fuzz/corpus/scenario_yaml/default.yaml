# The built-in default scenario: seventeen aircraft of eleven types around New York JFK
# (KJFK, 40.6398 N 73.7789 W): some on routes through the sample nav data (config/navdata/),
# some on vectors, with timed pilot commands; three departures parked on KJFK runways that take
# off in the first two minutes (then a route or a heading from 400 ft), and two arrivals on a
# 30 deg intercept heading cleared for the ILS to KJFK 04L. Positions are illustrative, not
# charted traffic flows. Format: config/scenarios/README.md.
name: default-kjfk
environment:
  isa_dev_K: 0
  winds:
    - {alt_ft: 0, dir_deg: 290, speed_kt: 12}
    - {alt_ft: 10000, dir_deg: 280, speed_kt: 35}
    - {alt_ft: 35000, dir_deg: 270, speed_kt: 80}
aircraft:
  - {callsign: DAL401, type: A320, lat: 40.95, lon: -73.40, heading_deg: 225, alt: 11000, speed: 280, squawk: 4101,
     route: [DPK, JFK045020, JFK090020, JFK135020]}
  - {callsign: AAL212, type: B738, lat: 40.30, lon: -73.30, heading_deg: 320, alt: FL140, speed: 300, squawk: 4102}
  - {callsign: BAW117, type: B744, lat: 41.20, lon: -72.90, heading_deg: 250, alt: FL330, speed: M0.84, squawk: 4103}
  - {callsign: UAE203, type: B77W, lat: 40.70, lon: -72.60, heading_deg: 270, alt: FL310, speed: M0.83, squawk: 4104}
  - {callsign: JBU618, type: A320, lat: 40.64, lon: -73.62, heading_deg: 90, alt: 4000, speed: 220, squawk: 4105, cleared_alt: FL170}
  - {callsign: DAL889, type: MD82, lat: 40.10, lon: -74.10, heading_deg: 45, alt: FL220, speed: 290, squawk: 4106}
  - {callsign: EDV515, type: CRJ9, lat: 41.05, lon: -74.20, heading_deg: 135, alt: FL180, speed: 280, squawk: 4107}
  - {callsign: RPA440, type: E75L, lat: 40.85, lon: -73.95, heading_deg: 180, alt: 8000, speed: 250, squawk: 4110}
  - {callsign: FDX52, type: AT72, lat: 40.40, lon: -73.90, heading_deg: 20, alt: 12000, speed: 200, squawk: 4111,
     route: [JFK225010, JFK270010, JFK315010, LGA]}
  - {callsign: PDT301, type: DH8D, lat: 41.15, lon: -73.50, heading_deg: 200, alt: 14000, speed: 230, squawk: 4112}
  - {callsign: EJA77, type: C550, lat: 40.55, lon: -74.30, heading_deg: 70, alt: FL240, speed: 250, squawk: 4113}
  - {callsign: N172SP, type: C172, lat: 40.78, lon: -73.10, heading_deg: 300, alt: 3000, speed: 100, squawk: 1200}
  # Departures: parked at the threshold (CRE callsign type AIRPORT/RWY), TAKEOFF at `takeoff`.
  - {callsign: DAL12, type: B738, runway: KJFK/31L, squawk: 4120, takeoff: "00:00:20", cleared_alt: 9000,
     route: [JFK315020, LGA330012]}
  - {callsign: JBU105, type: A320, runway: KJFK/22R, squawk: 4121, takeoff: "00:01:00",
     heading_after_takeoff: 180}
  - {callsign: PDT455, type: DH8D, runway: KJFK/04L, squawk: 4122, takeoff: "00:01:40", cleared_alt: 5000,
     route: [JFK045020, DPK]}
  # Arrivals: 14 and 20 nm from the 04L threshold, 3-4 nm right of the localizer, heading 001
  # (30 deg to the 031 deg course), cleared for the ILS below.
  - {callsign: JBU932, type: A320, lat: 40.3963, lon: -73.8879, heading_deg: 1, alt: 3000, speed: 180, squawk: 4130}
  - {callsign: DAL1440, type: B738, lat: 40.3020, lon: -73.9371, heading_deg: 1, alt: 4000, speed: 220, squawk: 4131}
commands:
  - {time: "00:00:05", command: "ILS JBU932 KJFK/04L"}
  - {time: "00:00:40", command: "ILS DAL1440 KJFK/04L"}
  - {time: "00:01:30", command: "SPD DAL1440 180"}
  - {time: "00:00:30", command: "ALT DAL401 6000"}
  - {time: "00:01:00", command: "HDG AAL212 270 L"}
  - {time: "00:01:30", command: "SPD BAW117 M0.80"}
  - {time: "00:02:00", command: "ALT UAE203 FL250 1500"}
  - {time: "00:02:00", command: "SPD JBU618 280"}
  - {time: "00:02:30", command: "ADDWPT RPA440 CRI"}
  - {time: "00:04:30", command: "DCT DAL889 COL"}
  - {time: "00:03:00", command: "ALT EDV515 FL120"}
  - {time: "00:03:00", command: "SPD RPA440 210"}
  - {time: "00:04:00", command: "HDG N172SP 120 R"}
  - {time: "00:05:00", command: "ALT EJA77 FL310"}
  - {time: "00:06:00", command: "HDG DAL889 90"}
