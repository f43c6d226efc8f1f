#include "usvplan/live/udp.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <utility>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"

namespace usvplan::live {

namespace {

std::string systemError(int err) { return std::strerror(err); }

struct Resolved {
  int family{AF_INET};
  std::string address;  // sockaddr bytes
};

Resolved resolve(const UdpEndpoint& e, bool passive) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = passive ? AI_PASSIVE : 0;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(e.port);
  const int rc = getaddrinfo(e.host.empty() ? nullptr : e.host.c_str(), port.c_str(), &hints, &found);
  if (rc != 0 || found == nullptr)
    throw Error(fmt::format("udp: cannot resolve '{}': {}", e.host, rc == EAI_SYSTEM ? systemError(errno) : gai_strerror(rc)));
  Resolved r{found->ai_family, std::string(reinterpret_cast<const char*>(found->ai_addr), found->ai_addrlen)};
  freeaddrinfo(found);
  return r;
}

int openSocket(int family) {
  const int fd = ::socket(family, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) throw Error(fmt::format("udp: socket: {}", systemError(errno)));
  return fd;
}

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

std::string UdpEndpoint::url() const {
  return host.find(':') != std::string::npos ? fmt::format("udp://[{}]:{}", host, port) : fmt::format("udp://{}:{}", host, port);
}

UdpEndpoint parseUdpUrl(std::string_view text, std::string_view option, bool allow_port_zero, bool scheme_optional) {
  const std::string key(option);
  const auto refuse = [&](const std::string& why) {
    return InputError("", key, fmt::format("'{}' is not udp://HOST:PORT: {}", text, why));
  };
  std::string_view rest = text;
  constexpr std::string_view scheme = "udp://";
  if (rest.substr(0, scheme.size()) == scheme) rest.remove_prefix(scheme.size());
  else if (!scheme_optional) {
    const auto sep = rest.find("://");
    throw refuse(sep == std::string_view::npos ? "no udp:// scheme" : fmt::format("scheme '{}', not udp", rest.substr(0, sep)));
  }
  UdpEndpoint e;
  std::string_view port_text;
  if (!rest.empty() && rest.front() == '[') {
    const auto close = rest.find(']');
    if (close == std::string_view::npos) throw refuse("an IPv6 address without its closing ']'");
    e.host = std::string(rest.substr(1, close - 1));
    if (close + 1 >= rest.size() || rest[close + 1] != ':') throw refuse("no :PORT after the IPv6 address");
    port_text = rest.substr(close + 2);
  } else {
    const auto colon = rest.rfind(':');
    if (colon == std::string_view::npos) throw refuse("no :PORT");
    e.host = std::string(rest.substr(0, colon));
    if (e.host.find(':') != std::string::npos) throw refuse("an IPv6 address must be in brackets, [::1]:PORT");
    port_text = rest.substr(colon + 1);
  }
  if (e.host.empty()) throw refuse("no host");
  for (const char c : e.host)
    if (static_cast<unsigned char>(c) <= 0x20 || c == '/' || c == '@' || static_cast<unsigned char>(c) >= 0x7F)
      throw refuse(fmt::format("the host has a character '{}' no host name has", c));
  unsigned port = 0;
  const auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (port_text.empty() || ec != std::errc{} || end != port_text.data() + port_text.size())
    throw refuse(fmt::format("port '{}' is not a number", port_text));
  if (port > 65535 || (port == 0 && !allow_port_zero)) throw refuse(fmt::format("port {} is not in 1-65535", port));
  e.port = static_cast<std::uint16_t>(port);
  return e;
}

SocketFd::~SocketFd() { closeFd(fd_); }
SocketFd::SocketFd(SocketFd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
SocketFd& SocketFd::operator=(SocketFd&& o) noexcept {
  if (this != &o) {
    closeFd(fd_);
    fd_ = std::exchange(o.fd_, -1);
  }
  return *this;
}

UdpSender::UdpSender(const UdpEndpoint& to) : to_(to) {
  const Resolved r = resolve(to, false);
  address_ = r.address;
  fd_ = SocketFd(openSocket(r.family));
}

bool UdpSender::send(std::string_view datagram) {
  if (fd_.get() < 0) throw Error("udp: send on a closed sender");
  const ssize_t n = ::sendto(fd_.get(), datagram.data(), datagram.size(), MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr*>(address_.data()), static_cast<socklen_t>(address_.size()));
  if (n == static_cast<ssize_t>(datagram.size())) return true;
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS || errno == ECONNREFUSED || errno == EINTR))
    return false;
  if (n >= 0) throw Error(fmt::format("udp: sent {} of {} bytes to {}", n, datagram.size(), to_.url()));
  throw Error(fmt::format("udp: send to {}: {}", to_.url(), systemError(errno)));
}

UdpReceiver::UdpReceiver(const UdpEndpoint& at) {
  const Resolved r = resolve(at, true);
  fd_ = SocketFd(openSocket(r.family));
  if (::bind(fd_.get(), reinterpret_cast<const sockaddr*>(r.address.data()), static_cast<socklen_t>(r.address.size())) != 0) {
    const int err = errno;  // fd_ closes the socket as the constructor throws
    throw Error(fmt::format("udp: bind {}: {}", at.url(), systemError(err)));
  }
  sockaddr_storage bound{};
  socklen_t len = sizeof bound;
  if (::getsockname(fd_.get(), reinterpret_cast<sockaddr*>(&bound), &len) == 0)
    port_ = ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                              : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
}

std::optional<std::string> UdpReceiver::receive(std::chrono::milliseconds timeout) {
  if (fd_.get() < 0) throw Error("udp: receive on a closed receiver");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  buffer_.resize(65536);  // the largest UDP datagram
  while (true) {
    const ssize_t n = ::recv(fd_.get(), buffer_.data(), buffer_.size(), 0);
    if (n >= 0) return std::string(buffer_.data(), static_cast<std::size_t>(n));
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR && errno != ECONNREFUSED)
      throw Error(fmt::format("udp: receive on port {}: {}", port_, systemError(errno)));
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd p{fd_.get(), POLLIN, 0};
    const int rc = ::poll(&p, 1, static_cast<int>(left.count()));
    if (rc < 0 && errno != EINTR) throw Error(fmt::format("udp: poll on port {}: {}", port_, systemError(errno)));
    if (rc == 0) return std::nullopt;
  }
}

}  // namespace usvplan::live
