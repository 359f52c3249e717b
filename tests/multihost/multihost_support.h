#pragma once
/// Test rig for several processes as one exercise (issue 16):
/// - NetLab: Linux network namespaces as hosts: a hub namespace holding a bridge, and one
///   namespace per host with a veth pair onto it, addresses 10.77.0.0/24 and a multicast route.
///   Everything lives in namespaces the lab creates (nothing touches the host's interfaces),
///   and the destructor deletes them. Needs root and iproute2; failure() says why not.
/// - Process: a child (tgf-server, tgf-router) run inside a namespace (or this one), with its
///   output in a log file; PR_SET_PDEATHSIG so none outlives the test; SIGTERM then SIGKILL.
/// - in_namespace(): runs a function on a thread that has entered a namespace, so sockets made
///   there belong to it (a socket keeps its namespace when used from any thread).
/// - LineClient: the control protocol over a connected TCP socket: one line out, one reply in.
/// - DisListener: a UDP socket (joined to a multicast group) decoding every ESPDU on its thread.

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "dis/records.h"

namespace tgf::mhtest {

using namespace std::chrono_literals;

class NetLab {
 public:
  /// Hosts named `hosts` ("s1", "rx"): the i-th gets 10.77.0.<first_octet + i>.
  explicit NetLab(const std::vector<std::string>& hosts);
  ~NetLab();
  NetLab(const NetLab&) = delete;
  NetLab& operator=(const NetLab&) = delete;
  const std::string& failure() const { return failure_; }
  /// The namespace name of a host ("tgfmh1234-s1").
  std::string ns(const std::string& host) const;
  std::string address(const std::string& host) const;

 private:
  bool run(const std::string& command);
  std::string prefix_;
  std::vector<std::string> hosts_;
  std::vector<std::string> created_;
  std::string failure_;
};

/// Runs `fn` on a thread inside network namespace `ns` ("" = this one); false when setns fails.
bool in_namespace(const std::string& ns, const std::function<void()>& fn);

class Process {
 public:
  Process(const std::string& exe, const std::vector<std::string>& args, std::string ns,
          std::filesystem::path log_file);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  std::string log() const;
  bool wait_for_log(const std::string& needle, std::chrono::milliseconds timeout = 60s);
  void kill_now();  ///< SIGKILL, reaped: a crash, not a clean stop
  bool running();

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::filesystem::path log_file_;
};

class LineClient {
 public:
  /// Connects to host:port from namespace `ns` ("" = this one).
  LineClient(const std::string& ns, const std::string& host, std::uint16_t port);
  ~LineClient();
  LineClient(const LineClient&) = delete;
  LineClient& operator=(const LineClient&) = delete;
  bool connected() const { return fd_ >= 0; }
  /// Sends a line and returns its reply ("<no reply>" if none came within `timeout`).
  std::string request(const std::string& line, std::chrono::milliseconds timeout = 30s);

 private:
  int fd_ = -1;
  std::string buffer_;
};

/// What a receiver heard of one entity.
struct Heard {
  std::string marking;
  std::uint64_t pdus = 0;
  bool deactivated = false;       ///< the last ESPDU was a deactivation
  bool ever_deactivated = false;  ///< one ESPDU was
  bool frozen = false;  ///< the last ESPDU had the Frozen bit
  std::chrono::steady_clock::time_point last;
};

struct EntityKey {
  std::uint16_t site = 0, application = 0, entity = 0;
  auto operator<=>(const EntityKey&) const = default;
};

class DisListener {
 public:
  /// Binds 0.0.0.0:port in namespace `ns` and joins `group` on `interface_address` (group ""
  /// = unicast only).
  DisListener(const std::string& ns, std::uint16_t port, const std::string& group,
              const std::string& interface_address);
  ~DisListener();
  DisListener(const DisListener&) = delete;
  DisListener& operator=(const DisListener&) = delete;
  bool ok() const { return fd_ >= 0; }
  std::map<EntityKey, Heard> entities() const;
  std::uint64_t decode_errors() const { return decode_errors_.load(); }

 private:
  void run();
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> decode_errors_{0};
  mutable std::mutex mutex_;
  std::map<EntityKey, Heard> heard_;
  std::thread thread_;
};

/// Polls `condition` until it holds or `timeout` passes.
bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds timeout = 60s);

}  // namespace tgf::mhtest
