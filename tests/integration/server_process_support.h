#pragma once
/// End-to-end test rig for the real tgf-server over loopback (issue 5, integration tests).
///
/// - TempDir: a private folder for scenario, config, trace and log files; removed at the end.
/// - ServerProcess: fork/exec of TGF_BIN_DIR/tgf-server with stdout+stderr in a log file; the
///   child gets PR_SET_PDEATHSIG, and the destructor sends SIGTERM (then SIGKILL after a grace
///   period), so no server outlives its test even when an assertion fails or the test crashes.
/// - ControlClient: blocking TCP client of the control socket: one line out, one reply line in.
/// - DisReceiver: a UDP socket on 127.0.0.1:0 and a thread that decodes every ESPDU and IFF PDU
///   with dis/ and converts them with GeographicLib (position, NED velocity) and
///   dis::orientation_reverse (true heading, pitch, bank).
/// - isa_cas_to_tas_mps: ICAO Doc 7488 standard atmosphere + compressible-flow CAS -> TAS,
///   written here from the published formulas so speed checks do not reuse adm/atmosphere.
/// Everything is 127.0.0.1 only. Waits poll a condition until a generous deadline; nothing is
/// asserted on elapsed wall time.

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dis/entity_state_pdu.h"
#include "dis/iff_pdu.h"

namespace tgf::itest {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/// Generous default deadline for conditions on a loaded 2-core machine.
inline constexpr std::chrono::milliseconds kLongWait = 60s;

/// Polls `condition` every `poll` until it holds (true) or `timeout` passes (false).
bool eventually(const std::function<bool()>& condition,
                std::chrono::milliseconds timeout = kLongWait,
                std::chrono::milliseconds poll = 20ms);

/// A fresh folder under the system temp directory, removed with its content on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to path()/name and returns the full path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

/// How a child process ended.
struct ExitStatus {
  bool exited = false;  ///< normal exit (code valid); false: killed by `signal`
  int code = -1;
  int signal = 0;
};

/// The real tgf-server as a child process.
class ServerProcess {
 public:
  /// Starts TGF_BIN_DIR/tgf-server with `args`; stdout and stderr go to `log_file`. The child
  /// starts with `blocked_signals` blocked (a signal sent early then waits, pending, for the
  /// server to unblock it).
  ServerProcess(const std::vector<std::string>& args, std::filesystem::path log_file,
                const std::vector<int>& blocked_signals = {});
  ~ServerProcess();  ///< SIGTERM, up to 20 s to exit, then SIGKILL; always reaps the child
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  /// Everything the server has written to stdout/stderr so far.
  std::string log() const;
  /// Waits until the log holds `needle`.
  bool wait_for_log(const std::string& needle, std::chrono::milliseconds timeout = kLongWait);
  /// The control port from the log line "control socket on 127.0.0.1:PORT" (nullopt: never
  /// came, or the server exited first).
  std::optional<std::uint16_t> control_port(std::chrono::milliseconds timeout = kLongWait);
  /// Sends SIGTERM.
  void terminate();
  /// Sends `sig`.
  void send_signal(int sig);
  pid_t pid() const { return pid_; }
  /// Waits for the child to end (nullopt on timeout; the child is then still running).
  std::optional<ExitStatus> wait_exit(std::chrono::milliseconds timeout = kLongWait);
  bool running();

 private:
  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
  std::filesystem::path log_file_;
};

/// Runs tgf-server to completion (for start-up errors and fast-time runs).
struct RunResult {
  std::optional<ExitStatus> status;  ///< nullopt: it did not end within the timeout (killed)
  std::string output;                ///< stdout + stderr
};
RunResult run_server(const std::vector<std::string>& args, const TempDir& dir,
                     std::chrono::milliseconds timeout = kLongWait);

/// A blocking line client of the control socket on 127.0.0.1:port.
class ControlClient {
 public:
  explicit ControlClient(std::uint16_t port);
  ~ControlClient();
  ControlClient(const ControlClient&) = delete;
  ControlClient& operator=(const ControlClient&) = delete;
  bool connected() const { return fd_ >= 0; }
  /// Sends one line (a newline is appended).
  void send_line(const std::string& line);
  /// The next reply line without its terminator; nullopt on timeout or end of stream.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout = kLongWait);
  /// Sends a line and returns its reply ("<no reply>" if none came).
  std::string request(const std::string& line);
  /// True when the server closes the connection within `timeout`.
  bool closed_by_server(std::chrono::milliseconds timeout = kLongWait);

 private:
  int fd_ = -1;
  std::string buffer_;
};

/// One decoded Entity State PDU, converted to geodetic terms.
struct EntityView {
  dis::EntityStatePdu pdu;
  Clock::time_point received;
  std::string marking;
  double lat_deg = 0, lon_deg = 0, h_m = 0;  ///< GeographicLib::Geocentric reverse, WGS-84
  double heading_deg = 0, pitch_deg = 0, bank_deg = 0;   ///< dis::orientation_reverse, true
  double v_north_mps = 0, v_east_mps = 0, v_up_mps = 0;  ///< GeographicLib local ENU rotation
  double ground_speed_mps() const;
  double track_deg() const;  ///< [0, 360)
  bool frozen() const;
  bool deactivated() const;
};

/// Receives DIS on 127.0.0.1:<ephemeral port> on its own thread and keeps every PDU decoded.
class DisReceiver {
 public:
  DisReceiver();
  ~DisReceiver();
  DisReceiver(const DisReceiver&) = delete;
  DisReceiver& operator=(const DisReceiver&) = delete;

  std::uint16_t port() const { return port_; }
  /// The server's pace (--speed): tgf scales the rates on the wire by it so that receivers'
  /// wall-clock dead reckoning follows the aircraft (README "DIS output"); decoded velocities
  /// are divided by it, so tests compare them with the simulated aircraft.
  void set_pace(double pace) { pace_.store(pace); }
  /// "127.0.0.1:PORT" for --dis-dest.
  std::string endpoint() const;

  /// Every ESPDU received for the entity whose marking is `marking`, in arrival order.
  std::vector<EntityView> history(const std::string& marking) const;
  std::optional<EntityView> latest(const std::string& marking) const;
  /// ESPDUs of `marking` received so far (a cursor for "the PDUs after this point").
  std::size_t count(const std::string& marking) const;
  /// Every IFF PDU whose emitter is the entity with this marking, in arrival order.
  std::vector<dis::IffPdu> iff_history(const std::string& marking) const;
  /// The markings heard so far.
  std::vector<std::string> markings() const;
  /// Datagrams that failed to decode (must stay 0: the server sends only well-formed PDUs).
  std::uint64_t decode_errors() const { return decode_errors_.load(); }

 private:
  void run();
  void handle(const std::byte* data, std::size_t size);

  std::atomic<double> pace_{1.0};
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> decode_errors_{0};
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<EntityView>> espdus_;  // by marking
  // Entities by application and number (several applications: server/entity_ids.h).
  static std::uint32_t entity_key(const dis::EntityId& id) {
    return (std::uint32_t{id.application} << 16) | id.entity;
  }
  std::map<std::uint32_t, std::string> marking_of_;        // entity key -> marking
  std::map<std::uint32_t, std::vector<dis::IffPdu>> iff_;  // by emitter entity key
  std::thread thread_;
};

/// A UDP socket on 127.0.0.1:0 for sending to (and receiving replies from) the server.
class UdpSocket {
 public:
  UdpSocket();
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  std::uint16_t port() const { return port_; }
  void send_to(std::uint16_t port, const std::byte* data, std::size_t size);
  /// The next datagram, or nullopt on timeout.
  std::optional<std::vector<std::byte>> receive(std::chrono::milliseconds timeout);

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

/// Options of a ServerRig run.
struct RigOptions {
  std::string scenario_yaml = "name: itest\n";  ///< written to scenario.yaml
  double speed = 10.0;                          ///< --speed
  std::vector<std::string> extra_args;          ///< appended to the command line
  bool connect = true;                          ///< open a ControlClient
};

/// Default options at another --speed.
inline RigOptions rig_at(double speed) {
  RigOptions o;
  o.speed = speed;
  return o;
}

/// The usual end-to-end set-up: a temp folder with a server config (DIS heartbeat 1 s, no
/// periodic log) and the scenario, a DisReceiver, the real server (control on 127.0.0.1:0,
/// DIS to the receiver, one worker thread) and a control client connected to it.
class ServerRig {
 public:
  explicit ServerRig(const RigOptions& options = {});
  TempDir dir;
  DisReceiver dis;
  std::unique_ptr<ServerProcess> server;
  std::unique_ptr<ControlClient> control;
  /// Why the set-up failed ("" when it worked), with the server log.
  std::string failure;
  bool ok() const { return failure.empty(); }
  /// The common command-line head: config, fleet, scenario, control, DIS destination.
  static std::vector<std::string> base_args(const TempDir& dir, const DisReceiver& dis,
                                            const std::filesystem::path& scenario);
};

/// A UDP port on 127.0.0.1 that was free a moment ago (for --dis-listen).
std::uint16_t free_udp_port();

/// ICAO standard atmosphere (troposphere, below 11 km) TAS from CAS at pressure altitude h_m.
double isa_cas_to_tas_mps(double cas_mps, double h_m);

/// Signed smallest difference b - a of two angles in degrees, in (-180, 180].
double angle_diff_deg(double a_deg, double b_deg);

/// True for an `OK` reply of the control protocol.
inline bool is_ok(const std::string& reply) { return reply.rfind("OK", 0) == 0; }

/// The value after "key " in a text reply ("... cas 250.0 kt ..." -> 250.0); nullopt if absent.
std::optional<double> reply_number(const std::string& reply, const std::string& key);

}  // namespace tgf::itest
