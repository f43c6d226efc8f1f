#include "usvplan/live/gpsd_client.hpp"

#include <fcntl.h>
#include <gps.h>
#include <netdb.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <thread>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"

namespace usvplan::live {

namespace {

using Clock = std::chrono::steady_clock;

UtcSeconds systemUtc() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::max(0.0, s)));
}

// Milliseconds from now to `t`, rounded up (poll(2) takes whole milliseconds; rounding down
// would spin through the last one).
int msUntil(Clock::time_point t) {
  const auto left = t - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return static_cast<int>(std::min<long long>(ms, 1000000));
}

// gps_stream writes to the socket with write(2): a gpsd that has just closed it would raise
// SIGPIPE and kill the program. Block the signal in this thread for the call and swallow one
// it raised.
int streamWithoutSigpipe(gps_data_t* d) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  sigset_t before;
  sigpending(&before);
  const int rc = gps_stream(d, WATCH_ENABLE | WATCH_JSON, nullptr);
  sigset_t after;
  sigpending(&after);
  if (sigismember(&after, SIGPIPE) == 1 && sigismember(&before, SIGPIPE) != 1) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return rc;
}

}  // namespace

void parseGpsdAddress(const std::string& text, GpsdClientOptions& options, const std::string& option) {
  const auto refuse = [&](const std::string& why) {
    return InputError("", option, fmt::format("'{}' is not HOST:PORT: {}", text, why));
  };
  std::string host, port = "2947";
  if (!text.empty() && text.front() == '[') {
    const auto close = text.find(']');
    if (close == std::string::npos) throw refuse("an IPv6 address without its closing ']'");
    host = text.substr(1, close - 1);
    if (close + 1 < text.size()) {
      if (text[close + 1] != ':') throw refuse("no :PORT after the IPv6 address");
      port = text.substr(close + 2);
    }
  } else {
    const auto colon = text.find(':');
    if (colon != std::string::npos && text.find(':', colon + 1) != std::string::npos)
      throw refuse("an IPv6 address must be in brackets, [::1]:PORT");
    host = text.substr(0, colon);
    if (colon != std::string::npos) port = text.substr(colon + 1);
  }
  if (host.empty()) throw refuse("no host");
  for (const char c : host)
    if (static_cast<unsigned char>(c) <= 0x20 || c == '/' || static_cast<unsigned char>(c) >= 0x7F)
      throw refuse(fmt::format("the host has a character '{}' no host name has", c));
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc{} || end != port.data() + port.size() || value == 0 || value > 65535)
    throw refuse(fmt::format("port '{}' is not in 1-65535", port));
  options.host = host;
  options.port = port;
}

struct GpsdClient::Impl {
  GpsdClientOptions options;
  GpsdDecoder decoder;
  std::unique_ptr<gps_data_t> data = std::make_unique<gps_data_t>();
  std::vector<char> message = std::vector<char>(16385, '\0');

  enum class State { Idle, Probing, Open } state{State::Idle};
  Clock::time_point next_attempt{Clock::now()};
  double backoff{0};       // the wait after the next failure
  int attempts{0};
  bool productive{false};  // this connection has delivered a line

  // The probe: a non-blocking connect to each address in turn, bounded by connect_timeout,
  // spread over as many polls as it takes. libgps's gps_open connects blocking, with the
  // system's timeout (minutes for a host that drops packets); it is called only once the probe
  // has reached gpsd.
  int probe_fd{-1};
  std::vector<std::string> probe_addresses;  // sockaddr bytes
  std::vector<int> probe_families;
  std::size_t probe_index{0};
  Clock::time_point probe_deadline{};
  std::string probe_error;

  explicit Impl(GpsdClientOptions o) : options(std::move(o)), decoder(options.decoder) {
    if (!options.clock) options.clock = systemUtc;
    options.initial_backoff = std::max(0.0, options.initial_backoff);
    options.backoff_factor = std::max(1.0, options.backoff_factor);
    options.max_backoff = std::max(options.initial_backoff, options.max_backoff);
    backoff = options.initial_backoff;
  }
  ~Impl() {
    closeProbe();
    if (state == State::Open) gps_close(data.get());
  }

  std::string where() const { return fmt::format("{}:{}", options.host, options.port); }

  void closeProbe() {
    if (probe_fd >= 0) ::close(probe_fd);
    probe_fd = -1;
  }

  // Schedules the next attempt after a failure and says when it is.
  double scheduleRetry() {
    const double wait = backoff;
    next_attempt = Clock::now() + seconds(wait);
    backoff = std::min(backoff * options.backoff_factor, options.max_backoff);
    return wait;
  }

  void failed(std::vector<GpsdReport>& out, const std::string& why) {
    closeProbe();
    state = State::Idle;
    const double wait = scheduleRetry();
    out.push_back(GpsdLink{GpsdLink::Kind::ConnectFailed, options.clock(), wait, attempts,
                           fmt::format("connect to gpsd at {}: {}; next attempt in {:.3g} s", where(), why, wait)});
  }

  void lost(std::vector<GpsdReport>& out, const std::string& why) {
    gps_close(data.get());
    state = State::Idle;
    if (productive) backoff = options.initial_backoff;
    productive = false;
    const double wait = scheduleRetry();
    out.push_back(GpsdLink{GpsdLink::Kind::Lost, options.clock(), wait, attempts,
                           fmt::format("lost gpsd at {}: {}; next attempt in {:.3g} s", where(), why, wait)});
  }

  // Starts a non-blocking connect to the next address; false when none is left.
  bool startProbe() {
    while (probe_index < probe_addresses.size()) {
      const std::size_t i = probe_index++;
      probe_fd = ::socket(probe_families[i], SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
      if (probe_fd < 0) {
        probe_error = std::strerror(errno);
        continue;
      }
      const auto& a = probe_addresses[i];
      if (::connect(probe_fd, reinterpret_cast<const sockaddr*>(a.data()), static_cast<socklen_t>(a.size())) == 0 ||
          errno == EINPROGRESS)
        return true;
      probe_error = std::strerror(errno);
      closeProbe();
    }
    return false;
  }

  void beginAttempt(std::vector<GpsdReport>& out) {
    ++attempts;
    probe_addresses.clear();
    probe_families.clear();
    probe_index = 0;
    probe_error = "no address";
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_NUMERICSERV;
    addrinfo* found = nullptr;
    const int rc = getaddrinfo(options.host.c_str(), options.port.c_str(), &hints, &found);
    if (rc != 0) {
      failed(out, rc == EAI_SYSTEM ? std::strerror(errno) : gai_strerror(rc));
      return;
    }
    for (const addrinfo* p = found; p != nullptr; p = p->ai_next) {
      probe_addresses.emplace_back(reinterpret_cast<const char*>(p->ai_addr), p->ai_addrlen);
      probe_families.push_back(p->ai_family);
    }
    freeaddrinfo(found);
    probe_deadline = Clock::now() + seconds(options.connect_timeout);
    if (!startProbe()) {
      failed(out, probe_error);
      return;
    }
    state = State::Probing;
  }

  // Advances the probe by at most until `deadline`.
  void continueProbe(std::vector<GpsdReport>& out, Clock::time_point deadline) {
    pollfd p{probe_fd, POLLOUT, 0};
    const int rc = ::poll(&p, 1, msUntil(std::min(deadline, probe_deadline)));
    if (rc == 0) {
      if (Clock::now() >= probe_deadline) failed(out, fmt::format("no answer within {} s", options.connect_timeout));
      return;
    }
    int err = 0;
    socklen_t len = sizeof err;
    if (rc < 0) err = errno == EINTR ? 0 : errno;
    else if (::getsockopt(probe_fd, SOL_SOCKET, SO_ERROR, &err, &len) != 0) err = errno;
    if (rc < 0 && err == 0) return;
    closeProbe();
    if (err != 0) {
      probe_error = std::strerror(err);
      if (!startProbe()) failed(out, probe_error);
      return;
    }
    open(out);
  }

  void open(std::vector<GpsdReport>& out) {
    std::memset(data.get(), 0, sizeof(gps_data_t));
    if (gps_open(options.host.c_str(), options.port.c_str(), data.get()) != 0) {
      failed(out, gps_errstr(errno));
      return;
    }
    if (streamWithoutSigpipe(data.get()) != 0) {
      gps_close(data.get());
      failed(out, "could not send ?WATCH");
      return;
    }
    // Non-blocking: gps_read then never waits in recv(2) for the rest of a line.
    const int flags = ::fcntl(data->gps_fd, F_GETFL);
    if (flags < 0 || ::fcntl(data->gps_fd, F_SETFL, flags | O_NONBLOCK) != 0) {
      gps_close(data.get());
      failed(out, fmt::format("fcntl: {}", std::strerror(errno)));
      return;
    }
    state = State::Open;
    productive = false;
    decoder.reset();
    out.push_back(GpsdLink{GpsdLink::Kind::Connected, options.clock(), 0.0, attempts,
                           fmt::format("connected to gpsd at {} (attempt {})", where(), attempts)});
  }

  // Every complete line already received.
  void drain(std::vector<GpsdReport>& out) {
    while (state == State::Open) {
      errno = 0;
      const int n = gps_read(data.get(), message.data(), static_cast<int>(message.size()));
      if (n > 0) {
        message.back() = '\0';
        out.push_back(decoder.decode(std::string_view(message.data(), strnlen(message.data(), message.size())),
                                     options.clock()));
        if (!productive) backoff = options.initial_backoff;
        productive = true;
        continue;
      }
      if (n == 0) return;  // no complete line yet
      lost(out, errno != 0 ? std::strerror(errno) : "gpsd closed the connection");
    }
  }

  std::vector<GpsdReport> poll(std::chrono::milliseconds timeout) {
    std::vector<GpsdReport> out;
    const auto deadline = Clock::now() + std::max(timeout, std::chrono::milliseconds{0});
    while (true) {
      switch (state) {
        case State::Idle:
          if (Clock::now() >= next_attempt) {
            beginAttempt(out);
          } else {
            if (!out.empty() || Clock::now() >= deadline) return out;
            std::this_thread::sleep_until(std::min(next_attempt, deadline));
          }
          break;
        case State::Probing:
          continueProbe(out, deadline);
          break;
        case State::Open: {
          drain(out);
          if (state != State::Open) break;
          if (!out.empty()) return out;
          pollfd p{data->gps_fd, POLLIN, 0};
          const int ms = msUntil(deadline);
          if (ms == 0) return out;
          const int rc = ::poll(&p, 1, ms);
          if (rc < 0 && errno != EINTR) lost(out, std::strerror(errno));
          if (rc == 0) return out;
          break;
        }
      }
      if (!out.empty() || Clock::now() >= deadline) return out;
    }
  }
};

GpsdClient::GpsdClient(GpsdClientOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
GpsdClient::~GpsdClient() = default;

std::vector<GpsdReport> GpsdClient::poll(std::chrono::milliseconds timeout) { return impl_->poll(timeout); }

bool GpsdClient::connected() const { return impl_->state == Impl::State::Open; }
int GpsdClient::attempts() const { return impl_->attempts; }
double GpsdClient::nextBackoff() const { return impl_->backoff; }
const GpsdClientOptions& GpsdClient::options() const { return impl_->options; }

void GpsdClient::disconnect() {
  impl_->closeProbe();
  if (impl_->state == Impl::State::Open) gps_close(impl_->data.get());
  impl_->state = Impl::State::Idle;
  impl_->productive = false;
  impl_->next_attempt = Clock::now();
}

}  // namespace usvplan::live
