#pragma once
// A real gpsd for a test: started as a child process of the test (fork/exec, under a /bin/sh
// guardian that stops it should the test die first) on loopback ports of its own,
// `gpsd -N -n -b -S <tcp port> udp://127.0.0.1:<udp port>` (foreground, polling its source
// without waiting for a client, read-only, never a system service), stopped by its pid at the
// end. Whatever is sent to udpPort() is gpsd's device input (NMEA, AIVDM); clients connect to
// 127.0.0.1:port().
//
//   usvplan::live_test::GpsdProcess gpsd;
//   if (!gpsd.available()) GTEST_SKIP() << gpsd.skipReason();
//   ASSERT_TRUE(gpsd.start()) << gpsd.log();
//   gpsd.send("$GPRMC,...*hh\r\n");
//   ... connect a GpsdClient to gpsd.host(), gpsd.portText() ...
//   gpsd.stop();  // or let the destructor do it; start() again brings it back on the same ports
//
// Every wait is bounded: start() gives gpsd `start_timeout` to accept a TCP connection, stop()
// gives it 2 s to exit after SIGTERM before SIGKILL.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace usvplan::live_test {

/// gpsd's path: /usr/sbin/gpsd, or the first `gpsd` on PATH; nullopt when there is none.
inline std::optional<std::filesystem::path> findProgram(const std::string& name,
                                                        const std::vector<std::string>& usual = {}) {
  namespace fs = std::filesystem;
  for (const auto& p : usual)
    if (::access(p.c_str(), X_OK) == 0) return fs::path(p);
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin:/usr/sbin:/sbin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

/// A loopback port nobody listens on now: binds port 0 of 127.0.0.1 (`type` SOCK_STREAM or
/// SOCK_DGRAM), reads the port the system chose, closes. 0 when the system refuses.
inline std::uint16_t freeLoopbackPort(int type) {
  const int fd = ::socket(AF_INET, type, 0);
  if (fd < 0) return 0;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  std::uint16_t port = 0;
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

/// True when something accepts a TCP connection on 127.0.0.1:port within `timeout`.
inline bool tcpAccepts(std::uint16_t port, std::chrono::milliseconds timeout) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  if (!ok && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    int err = 0;
    socklen_t len = sizeof err;
    ok = ::poll(&p, 1, static_cast<int>(timeout.count())) == 1 &&
         ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) == 0 && err == 0;
  }
  ::close(fd);
  return ok;
}

class GpsdProcess {
 public:
  struct Options {
    std::chrono::milliseconds start_timeout{5000};
    int debug_level{1};  ///< gpsd -D; the log goes to log()
    std::vector<std::string> extra_args;
  };

  GpsdProcess() : GpsdProcess(Options{}) {}
  explicit GpsdProcess(Options options) : options_(std::move(options)) {
    program_ = findProgram("gpsd", {"/usr/sbin/gpsd", "/usr/local/sbin/gpsd"});
    log_path_ = std::filesystem::temp_directory_path() /
                ("usvplan-gpsd-" + std::to_string(::getpid()) + "-" + std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".log");
  }
  ~GpsdProcess() {
    stop();
    std::error_code ec;
    std::filesystem::remove(log_path_, ec);
  }
  GpsdProcess(const GpsdProcess&) = delete;
  GpsdProcess& operator=(const GpsdProcess&) = delete;

  bool available() const { return program_.has_value(); }
  std::string skipReason() const {
    return "gpsd is not installed (Debian package gpsd; scripts/install-deps.sh installs it): the real-gpsd tests need it";
  }

  /// Starts gpsd (on the ports of the previous start, if any, so a client can reconnect) and
  /// waits until it accepts connections. false, with the reason in log(), when it does not
  /// within start_timeout. A first start that loses a race for its ports tries fresh ones.
  bool start() {
    if (!program_) return false;
    stop();
    const bool fresh = port_ == 0;
    for (int tries = 0; tries < (fresh ? 3 : 1); ++tries) {
      if (fresh) {
        port_ = freeLoopbackPort(SOCK_STREAM);
        udp_port_ = freeLoopbackPort(SOCK_DGRAM);
      }
      if (port_ == 0 || udp_port_ == 0) return false;
      if (spawn() && waitReady()) return true;
      stop();
      if (!fresh) break;
      port_ = 0;
    }
    return false;
  }

  /// SIGTERM to gpsd, SIGKILL after 2 s; waits for it. Only this object's gpsd is touched.
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    if (!reap(std::chrono::milliseconds{2000})) kill();
    pid_ = -1;
  }

  /// SIGKILL to gpsd: it vanishes without a goodbye (a crash, a power cut).
  void kill() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGUSR1);
    if (!reap(std::chrono::milliseconds{2000})) {
      ::kill(pid_, SIGKILL);  // the guardian itself; gpsd has had its SIGKILL
      reap(std::chrono::milliseconds{2000});
    }
    pid_ = -1;
  }

  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return false;
    }
    return true;
  }

  /// Sends one datagram to gpsd's UDP source. false when it could not be sent.
  bool send(std::string_view datagram) const {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) return false;
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(udp_port_);
    const ssize_t n = ::sendto(fd, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::close(fd);
    return n == static_cast<ssize_t>(datagram.size());
  }

  std::string host() const { return "127.0.0.1"; }
  std::uint16_t port() const { return port_; }
  std::string portText() const { return std::to_string(port_); }
  std::uint16_t udpPort() const { return udp_port_; }
  pid_t pid() const { return pid_; }  ///< the guardian's
  /// What gpsd wrote to stdout and stderr so far (for a failure message).
  std::string log() const {
    std::ifstream in(log_path_);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    if (text.size() > 4000) text = "…" + text.substr(text.size() - 4000);
    return "gpsd log (" + log_path_.string() + "):\n" + text;
  }

 private:
  // gpsd runs under a small /bin/sh guardian, the child this object knows: gpsd drops root's
  // privileges at start, and a change of credentials clears PR_SET_PDEATHSIG, so the guardian
  // (which keeps it) is what the kernel signals if the test dies before stop() (a crash, a
  // SIGPIPE); its trap then stops gpsd. SIGTERM to the guardian stops gpsd, SIGUSR1 kills it.
  bool spawn() {
    static constexpr const char* kGuardian =
        "trap 'kill -TERM $g 2>/dev/null' TERM HUP INT; trap 'kill -KILL $g 2>/dev/null' USR1; "
        "\"$@\" & g=$!; while kill -0 $g 2>/dev/null; do wait $g; done";
    std::vector<std::string> args = {"/bin/sh", "-c", kGuardian, "gpsd-guardian", program_->string(), "-N", "-n", "-b",
                                     "-S", std::to_string(port_)};
    if (options_.debug_level > 0) {
      args.push_back("-D");
      args.push_back(std::to_string(options_.debug_level));
    }
    for (const auto& a : options_.extra_args) args.push_back(a);
    args.push_back("udp://127.0.0.1:" + std::to_string(udp_port_));
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) return false;
    if (pid == 0) {  // the child: async-signal-safe calls only
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(127);  // the test is already gone
      const int in = ::open("/dev/null", O_RDONLY);
      const int out = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (in >= 0) ::dup2(in, STDIN_FILENO);
      if (out >= 0) {
        ::dup2(out, STDOUT_FILENO);
        ::dup2(out, STDERR_FILENO);
      }
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    pid_ = pid;
    return true;
  }

  bool waitReady() {
    const auto deadline = std::chrono::steady_clock::now() + options_.start_timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (!running()) return false;  // gpsd gave up (a port taken, a bad option): see log()
      if (tcpAccepts(port_, std::chrono::milliseconds{200})) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds{50});
    }
    return false;
  }

  bool reap(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_ || (r < 0 && errno == ECHILD)) return true;
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds{10});
    }
  }

  Options options_;
  std::optional<std::filesystem::path> program_;
  std::filesystem::path log_path_;
  pid_t pid_{-1};
  std::uint16_t port_{0}, udp_port_{0};
};

}  // namespace usvplan::live_test
