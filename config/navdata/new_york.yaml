# Sample navigation data: the New York terminal area (KJFK / KEWR).  Format: README.md.
#
# Sources and accuracy (read before use):
# - Airport reference points and elevations: FAA Form 5010 airport master records (JFK
#   40-38-23.1040N 073-46-44.1320W 13 ft; EWR 40-41-33.0000N 074-10-07.2000W 18 ft), as
#   reproduced by nycaviation.com airport pages. Runway lengths: FAA 5010 / Port Authority.
# - VOR/DME positions: FAA NASR / IFR en-route chart positions, transcribed to 1e-4 deg from
#   public FAA data WITHOUT network access to re-check the current 28-day cycle: treat them as
#   approximate (a few hundred metres at most). Frequencies are the published ones.
# - Runway thresholds: APPROXIMATE (+-150 m): the approach end placed from the FAA airport
#   diagram (EWR 04L 950 ft left of 04R, the published spacing) and the far end computed
#   from the published length and the true course (magnetic runway heading + 13 deg W). Good for simulation, not for navigation.
# - Fixes: defined by the FAA fix-radial-distance convention (e.g. JFK090010 = JFK VOR/DME, 090
#   true radial, 10 nm), so their positions follow exactly from the stations above. They are
#   not published RNAV waypoints (a real fix list would need the licensed FAA CIFP data check).
region: "New York terminal area (KJFK, KEWR)"
navaids:
  - {id: JFK, name: "Kennedy", type: "VOR/DME", freq: 115.9, lat: 40.63299, lon: -73.77136, elev_ft: 13, mag_var_deg: -13}
  - {id: CRI, name: "Canarsie", type: "VOR/DME", freq: 112.3, lat: 40.61248, lon: -73.89386, elev_ft: 10, mag_var_deg: -13}
  - {id: LGA, name: "La Guardia", type: "VOR/DME", freq: 113.1, lat: 40.78372, lon: -73.86844, elev_ft: 10, mag_var_deg: -13}
  - {id: COL, name: "Colts Neck", type: "VOR/DME", freq: 115.4, lat: 40.31192, lon: -74.15969, elev_ft: 150, mag_var_deg: -13}
  - {id: DPK, name: "Deer Park", type: "VOR/DME", freq: 117.7, lat: 40.79175, lon: -73.30369, elev_ft: 140, mag_var_deg: -13}
fixes:
  - {id: JFK000010, from: JFK, radial_true_deg: 0, dme_nm: 10}
  - {id: JFK000020, from: JFK, radial_true_deg: 0, dme_nm: 20}
  - {id: JFK045010, from: JFK, radial_true_deg: 45, dme_nm: 10}
  - {id: JFK045020, from: JFK, radial_true_deg: 45, dme_nm: 20}
  - {id: JFK090010, from: JFK, radial_true_deg: 90, dme_nm: 10}
  - {id: JFK090020, from: JFK, radial_true_deg: 90, dme_nm: 20}
  - {id: JFK135010, from: JFK, radial_true_deg: 135, dme_nm: 10}
  - {id: JFK135020, from: JFK, radial_true_deg: 135, dme_nm: 20}
  - {id: JFK180010, from: JFK, radial_true_deg: 180, dme_nm: 10}
  - {id: JFK180020, from: JFK, radial_true_deg: 180, dme_nm: 20}
  - {id: JFK225010, from: JFK, radial_true_deg: 225, dme_nm: 10}
  - {id: JFK225020, from: JFK, radial_true_deg: 225, dme_nm: 20}
  - {id: JFK270010, from: JFK, radial_true_deg: 270, dme_nm: 10}
  - {id: JFK270020, from: JFK, radial_true_deg: 270, dme_nm: 20}
  - {id: JFK315010, from: JFK, radial_true_deg: 315, dme_nm: 10}
  - {id: JFK315020, from: JFK, radial_true_deg: 315, dme_nm: 20}
  - {id: CRI200010, from: CRI, radial_true_deg: 200, dme_nm: 10}
  - {id: CRI250010, from: CRI, radial_true_deg: 250, dme_nm: 10}
  - {id: COL000015, from: COL, radial_true_deg: 0, dme_nm: 15}
  - {id: COL060015, from: COL, radial_true_deg: 60, dme_nm: 15}
  - {id: COL300015, from: COL, radial_true_deg: 300, dme_nm: 15}
  - {id: DPK090015, from: DPK, radial_true_deg: 90, dme_nm: 15}
  - {id: DPK180015, from: DPK, radial_true_deg: 180, dme_nm: 15}
  - {id: DPK270015, from: DPK, radial_true_deg: 270, dme_nm: 15}
  - {id: LGA330012, from: LGA, radial_true_deg: 330, dme_nm: 12}
  - {id: LGA030012, from: LGA, radial_true_deg: 30, dme_nm: 12}
airports:
  - id: KJFK
    name: "John F Kennedy Intl"
    lat: 40.63975
    lon: -73.77893
    elev_ft: 13
    mag_var_deg: -13
    runways:
      - {id: "04L", lat: 40.62200, lon: -73.78560, elev_ft: 12, true_course_deg: 31.1, length_ft: 12079}
      - {id: "22R", lat: 40.65035, lon: -73.76306, elev_ft: 13, true_course_deg: 211.1, length_ft: 12079}
      - {id: "13R", lat: 40.64840, lon: -73.81630, elev_ft: 13, true_course_deg: 121.1, length_ft: 14511, ils: false}
      - {id: "31L", lat: 40.62785, lon: -73.77142, elev_ft: 12, true_course_deg: 301.1, length_ft: 14511}
  - id: KEWR
    name: "Newark Liberty Intl"
    lat: 40.69250
    lon: -74.16867
    elev_ft: 18
    mag_var_deg: -13
    runways:
      - {id: "04R", lat: 40.67540, lon: -74.17870, elev_ft: 11, true_course_deg: 25.9, length_ft: 10000}
      - {id: "22L", lat: 40.70006, lon: -74.16291, elev_ft: 17, true_course_deg: 205.9, length_ft: 10000}
      - {id: "04L", lat: 40.67654, lon: -74.18179, elev_ft: 17, true_course_deg: 25.9, length_ft: 11000}
      - {id: "22R", lat: 40.70366, lon: -74.16442, elev_ft: 11, true_course_deg: 205.9, length_ft: 11000}
