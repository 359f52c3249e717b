# Cessna 172S Skyhawk SP (IO-360-L2A): tgf open fleet file (format: config/aircraft/README.md).
# Written by tools/fleet/derive.py from the public facts in tools/fleet/facts.py; edit those
# and re-run rather than editing this file. Licence: MIT (part of tgf). No BADA, EUROCONTROL
# demo, OpenAP or APD data. [OPS] = typical operating choice, [PROPOSED] = engineering choice,
# [to verify] = public fact entered from the named document, still to be checked against it.
format: tgf-aircraft-1
icao: C172
name: "Cessna 172S Skyhawk SP (IO-360-L2A)"
synonyms: [C150, C152, C170, C177, C182, P28A]  # light singles flown with the C172S model (approximation)
wake: light  # ICAO Doc 8643 Aircraft Type Designators: C172 L; consistent with the ICAO mass limits (tests/adm/fleet_test.cpp), verified
transponder: true  # Mode S / Mode C equipped (civil IFR / controlled-airspace carriage)

mass:
  max_kg: 1157  # MTOW: Cessna 172S POH section 2, 2,550 lb (uvairlines in perf-data.md)
  min_kg: 762  # OEW: Cessna 172S empty weight 1,680 lb (AOPA, quoted in perf-data.md)
  ref_kg: 999  # [PROPOSED] OEW + 0.6 (MTOW - OEW)
  max_payload_kg: 395  # MZFW 1157 (Cessna 172S POH (no zero-fuel limit; payload bounded by MTOW) [to verify]) - OEW
  gw_ft_per_kg: 22.0  # derived: G_w, m/delta constant at fixed M and CL in the isothermal layer: (R T_trop/g0) ln(m_max/m_min)/(m_max - m_min)

envelope:
  vmo_kt: 129  # Cessna 172S POH section 2, VNO 129 KIAS (maximum structural cruising speed) [to verify]
  mmo: 0.254  # derived: no published MMO: Mach of VMO at h_MO, ISA
  max_operating_altitude_ft: 14000  # h_MO: Cessna 172S POH section 1, service ceiling 14,000 ft (perf-data.md)
  max_altitude_mtow_ft: 14000  # H_max, derived: ROCD(m_max, ISA, max climb thrust, climb schedule) = 100 fpm at 17180 ft (capped at h_MO); G_t = (H(ISA+C_Tc4+15) - H(ISA))/15 K from the same search
  gt_ft_per_K: -76.0  # derived: G_t, see H_max

aerodynamics:
  wing_area_m2: 16.2  # Cessna 172S POH section 1, 174 ft^2 (perf-data.md)
  clbo: 1.538  # derived: CLbo = CLmax clean; k = 0 (BADA applies no buffet limit to pistons)
  k_buffet: 0.0  # derived: see clbo
  # V_stall at ref_kg, CAS. POH stall speeds at MTOW scaled by sqrt(m_ref/MTOW); IC/TO (flaps 10) and AP (flaps 20) at 30 % / 60 % of the CLmax step from clean to landing.
  # CR polar: CD0 = Cfe 0.0055 (Raymer T12.3) x Swet 64.7 m^2 (Roskam I T3.5, MTOW) / S 16.20; CD2 = 1/(pi e AR), AR = b^2/S = 7.469, e = 1/(1.05 + 0.007 pi AR) = 0.8236 (Obert).
  # Other configurations: CD0 + flap dCD0 (0.01, 0.015, 0.035, 0.065), e x (0.8, 0.775, 0.75, 0.725) / 0.825 (Roskam I Table 3.6 mid-range).
  configurations:
    CR: {vstall_kt: 49.2, cd0: 0.02195, cd2: 0.05175}
    IC: {vstall_kt: 47.7, cd0: 0.03195, cd2: 0.05336}
    TO: {vstall_kt: 47.7, cd0: 0.03695, cd2: 0.05509}
    AP: {vstall_kt: 46.3, cd0: 0.05695, cd2: 0.05692}
    LD: {vstall_kt: 44.6, cd0: 0.08695, cd2: 0.05889}
  gear_cd0: 0.02  # Roskam I Table 3.6 landing gear dCD0, mid-range
  spoiler_cd0: 0.0  # [PROPOSED] speed brakes fully out (none in flight)
  spoiler_cd2: 0.0  # [PROPOSED] no induced-drag increment
  brakes_cd2: 0.0  # [PROPOSED] as BADA's usual value

engine:
  type: piston  # 1 x Lycoming IO-360-L2A
  count: 1  # Cessna 172S POH section 1 [to verify]
  spool_time_s: 2.0  # seed 5.56 k_lag, time to spool from zero to maximum thrust [PROPOSED]
  max_climb_thrust:  # derived: LSQ of T = eta_p(V) P(h)/V over 0-14000 ft and 75-108 KCAS, P = 134.2 kW x (1.132 sigma - 0.132) (Gagg & Ferrar); eta_p 0.539 at Vy from the POH climb rate 730 fpm at MTOW, SL, 0.8 at cruise (Raymer T3.4)
    ctc1_N: 1471.57
    ctc2_ft: 29136.0
    ctc3_N_kt: 28181.3
    ctc4_K: 0.0  # derived: no flat rating; C_Tc5 = 1/T0: power ~ density ~ 1/T at constant pressure
    ctc5_per_K: 0.00347
  descent_thrust:  # derived: idle = 0.07 / k_climb (ICAO LTO idle, lapsing as max climb thrust), above and below hp_des = H_max,app 8000 ft; app/ld: thrust for a 3 deg path at 1.3 Vs + 5 kt, MLW, SL, over max thrust
    ctdes_low: 0.07
    ctdes_high: 0.07
    hp_des_ft: 8000.0
    ctdes_app: 0.3772
    ctdes_ld: 0.6972
    vdes_ref_kt: 108  # the descent CAS of the procedures
    mdes_ref: 0.2  # the descent Mach of the procedures
  fuel:  # derived: C_f1 = c_bhp 0.4 lb/(hp h) (Raymer T3.4) x 75 % of 180 hp; C_f3 the same at 30 % power
    cf1_kg_per_min: 0.40815
    cf3_kg_per_min: 0.16326  # derived: C_f1 = c_bhp 0.4 lb/(hp h) (Raymer T3.4) x 75 % of 180 hp; C_f3 the same at 30 % power
    cfcr: 1.0  # no independent cruise fuel data: no correction

ground:
  takeoff_length_m: 497  # Cessna 172S POH section 5, take-off distance over a 50 ft obstacle at 2,550 lb, SL ISA, 1,630 ft [to verify]
  landing_length_m: 407  # Cessna 172S POH section 5, landing distance over 50 ft obstacle, 1,335 ft [to verify]
  span_m: 11.0  # Cessna 172S POH section 1, 36 ft 1 in (perf-data.md)
  length_m: 8.28  # Cessna 172S POH section 1, 27 ft 2 in [to verify]

procedures:  # BADA APF form; one row serves the low, average and high masses
  climb: {v1_kt: 75, v2_kt: 75, mach: 0.2}  # [OPS] Cessna 172S POH Vy 74 KIAS at sea level
  cruise: {v1_kt: 108, v2_kt: 108, mach: 0.2}  # [OPS] Cessna 172S cruise about 120 KTAS at 8,000 ft
  descent: {mach: 0.2, v2_kt: 108, v1_kt: 108}  # [OPS] cruise descent
  cruise_level_fl: 80  # [OPS] typical cruise altitude 8,000 ft

roll:  # seed 2.15 recommended defaults (30 deg bank in about 2 s); tunable per type
  omega_n_rad_s: 2.0
  zeta: 1.0
alpha_display:  # seed 2.57 nominal display constants
  cl0: 0.2
  cla_per_rad: 10.0
