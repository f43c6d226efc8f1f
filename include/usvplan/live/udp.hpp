#pragma once
// UDP over POSIX sockets: parsing "udp://HOST:PORT", a datagram sender (the autopilot's
// commands, hil's NMEA and AIVDM to gpsd) and a non-blocking receiver (hil's commands in, the
// tests' autopilot). IPv4 and IPv6; HOST is a name, a dotted quad or an [IPv6] literal.
//
// Errors: a bad address is a usvplan::InputError (exit code 2, names the option); a socket the
// system refuses (socket, bind, a send error other than a full buffer) is a usvplan::Error with
// the system's reason.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace usvplan::live {

struct UdpEndpoint {
  std::string host;      ///< as written, without the brackets of an IPv6 literal
  std::uint16_t port{0};
  /// "udp://HOST:PORT" again (brackets restored for IPv6).
  std::string url() const;
};

/// Parses "udp://HOST:PORT" (also "HOST:PORT" when `scheme_optional`). Port 1-65535, or 0 when
/// `allow_port_zero` (a receiver bound to any free port). Throws InputError naming `option`
/// (e.g. "--autopilot") for anything else.
UdpEndpoint parseUdpUrl(std::string_view text, std::string_view option = "udp address", bool allow_port_zero = false,
                        bool scheme_optional = false);

/// A socket's file descriptor, owned: closed with its owner, moved (leaving -1 behind), never
/// copied. What makes the sender and the receiver movable and not copyable.
class SocketFd {
 public:
  explicit SocketFd(int fd = -1) : fd_(fd) {}
  ~SocketFd();
  SocketFd(SocketFd&& other) noexcept;
  SocketFd& operator=(SocketFd&& other) noexcept;
  SocketFd(const SocketFd&) = delete;
  SocketFd& operator=(const SocketFd&) = delete;

  int get() const { return fd_; }

 private:
  int fd_;
};

/// Sends datagrams to one endpoint (resolved once, at construction).
class UdpSender {
 public:
  explicit UdpSender(const UdpEndpoint& to);

  /// Sends one datagram. false when the kernel dropped it (a full buffer: EAGAIN, ENOBUFS, or
  /// an ICMP refusal from an earlier send); throws usvplan::Error for any other failure (a
  /// datagram too long, a network that is down).
  bool send(std::string_view datagram);
  const UdpEndpoint& to() const { return to_; }

 private:
  UdpEndpoint to_;
  SocketFd fd_;
  std::string address_;  ///< the resolved sockaddr bytes
};

/// Receives datagrams on a bound port without ever blocking longer than asked.
class UdpReceiver {
 public:
  /// Binds `at` (host "0.0.0.0" or "::" for every interface; port 0 = a free port, see port()).
  explicit UdpReceiver(const UdpEndpoint& at);

  /// The next datagram, waiting at most `timeout` (0 = only what has arrived); nullopt when none.
  std::optional<std::string> receive(std::chrono::milliseconds timeout = std::chrono::milliseconds{0});
  /// The port bound (the one chosen when port 0 was asked).
  std::uint16_t port() const { return port_; }

 private:
  SocketFd fd_;
  std::uint16_t port_{0};
  std::vector<char> buffer_;  ///< kept between calls: no 64 kB allocation per datagram
};

}  // namespace usvplan::live
