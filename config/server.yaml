# tgf-server defaults. Every key is optional; the command line wins over this file.
# Relative paths are taken from this file's folder. Booleans: true/false, yes/no, on/off.
# Generated from server/server_settings.cpp (tgf-server --print-config-yaml); edit the
# table there, then regenerate: tests/server/server_settings_test.cpp checks this file.
dt_s: 0.1                          # Simulation step [s]; [0.001, 10]; --dt
threads: 0                         # Worker threads; 0 = the hardware's; [0, 1024]; --threads
# Base seed of every per-aircraft random process; [0, 9007199254740991]; --seed
seed: 1
# Pace: simulated seconds per wall-clock second (RATE changes it at run time); [0.01, 1000]; --speed
speed: 1
# Lateness after which the schedule is re-anchored (reported as slip) [s]; [0.001, 3600]
max_lag_s: 1
fleet_dir: aircraft                # Open-fleet aircraft directory; --fleet
# Nav data directory: fixes, VOR/DMEs, airports, in tgf's YAML and in BlueSky's nav.dat/fix.dat/airports.dat/apt.dat (config/navdata/README.md); --navdata
navdata_dir: navdata
# Waypoints DEFWPT (and a scenario's waypoints) may define; past it DEFWPT is refused; [0, 1000000]; --max-user-waypoints
max_user_waypoints: 10000
# A licensed BADA 3 directory (OPF/APF/GPF/SYNONYM.NEW); its types win; --bada
# bada_dir: /path/to/BADA_3
# Scenario: YAML (.yaml/.yml) or BlueSky script (.scn); --scenario
# scenario: scenarios/default.yaml
# A .scn line tgf cannot honour stops the load (default: a warning, as BlueSky); --strict
scenario_strict: false
# standin: a designator without a model flies as the stand-in of config/type_standins.yaml; refuse: CRE refuses it; standin, refuse; --unknown-type
unknown_type: standin

# bank_limits:
#   # Nominal bank in climb, cruise, descent and approach (seed 7) [deg]; [1, 70]
#   nominal_deg: 30
#   # Maximum bank in climb, cruise, descent and approach [deg]; [1, 70]
#   max_deg: 45
#   takeoff_landing_nominal_deg: 15 # Nominal bank at take-off and landing [deg]; [1, 70]
#   takeoff_landing_max_deg: 25    # Maximum bank at take-off and landing [deg]; [1, 70]

dis:
  enabled: true                    # Publish DIS (the flag turns it off); --no-dis
  version: 7                       # DIS protocol version; [6, 7]; --dis-version
  exercise: 1                      # DIS exercise ID; [1, 255]; --exercise
  site: 1                          # DIS site ID; [1, 65534]; --site
  application: 1                   # DIS application ID; [1, 65534]; --app
  # DIS application IDs the entities are spread over, from dis.application on (65,533 entities each; 64 hold 4.19 million); [1, 64]; --dis-applications
  applications: 1
  # DIS destination: unicast, broadcast (with dis.broadcast) or multicast group; HOST:PORT; --dis-dest
  destination: 127.0.0.1:3000
  broadcast: false                 # Allow a broadcast destination
  multicast_ttl: 1                 # Multicast time to live; [1, 255]
  # Local address of the multicast interface; empty = the system's choice
  multicast_interface: ""
  # Bundle PDUs into datagrams up to this size; 0 = one PDU per datagram (Wireshark dissects only the first); [0, 8192]; --dis-bundle
  bundle_max_bytes: 0
  # Dead-reckoning algorithm announced and applied; fpw, rpw, rvw, fvw
  dr_algorithm: rvw
  # Dead-reckoning position error that sends an ESPDU [m]; [0.01, 100000]
  position_threshold_m: 1
  # Dead-reckoning orientation error that sends an ESPDU [deg]; [0.01, 180]
  orientation_threshold_deg: 3
  # Longest interval between two ESPDUs of an entity [s]; [0.1, 3600]
  heartbeat_s: 5
  # PDU timestamps: absolute (host clock synchronised to UTC) or relative; absolute, relative
  time_reference: absolute
  # UDP port for DIS exercise control in (Start/Resume, Stop/Freeze, answered with Acknowledge); 0 = off; [0, 65535]; --dis-listen
  listen_port: 0
  # Local address of the exercise-control port; loopback unless dis.listen_allow_remote
  listen_address: 127.0.0.1
  # Allow a non-loopback exercise-control address (DIS carries no credential: prefer an allow-list); --dis-listen-allow-remote
  listen_allow_remote: false
  # Comma-separated IP addresses whose exercise control is heard; empty = any sender; --dis-listen-allow-from
  listen_allow_from: ""
  # SISO-REF-010 entity type of each ICAO designator (tools/fleet/derive.py writes it)
  entity_types: dis_entity_types.yaml

control:
  enabled: true                    # Open the control socket (the flag turns it off); --no-control
  address: 127.0.0.1               # Control socket address; loopback unless you choose otherwise
  port: 5757                       # Control socket port; 0 = any free port; [0, 65535]
  # Shared token clients must send first (AUTH token); required for any non-loopback address; --token
  token: ""
  # Read the token from this file's first line (unlike --token, not shown in /proc/PID/cmdline); TGF_TOKEN in the environment is the other way; --token-file
  # token_file: control.token
  # Allow a non-loopback control address without a token (not recommended); --allow-remote-without-token
  allow_remote_without_token: false
  max_sessions: 64                 # Control connections served at once; [1, 10000]
  # Of max_sessions, slots only a loopback client gets (the local operator's); [0, 9999]
  loopback_reserved: 1
  # Close a control session that sends nothing for this long; 0 = never; [0, 86400]; --idle-timeout
  idle_timeout_s: 300
  # Close a control session whose replies wait this long to be read [s]; [0.1, 3600]
  write_timeout_s: 10

logging:
  # Log level; trace, debug, info, warn, error, critical, off; --log-level
  level: info
  file: ""                         # Also log to this file; empty = console only; --log-file
  # Seconds between status log lines; 0 = off; [0, 86400]; --stats-interval
  stats_interval_s: 10

trace:
  # file: trace.csv                # Write a CSV trace (one row per aircraft per interval); --trace
  # Record every DIS datagram sent as a pcap (Wireshark, tgf-replay); --record
  # record_pcap: run.pcap
  # Record the run's configuration and every command with its tick, for --replay-journal (docs/reproducing-incidents.md); --journal
  # journal: run.journal
  # Simulated seconds between trace rows; [0.001, 86400]; --trace-interval
  interval_s: 1
