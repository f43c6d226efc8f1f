#pragma once
// A gpsd client over gpsd's own library (libgps: gps_open, gps_stream(WATCH_ENABLE|WATCH_JSON),
// gps_read, gps_close; gpsd 3.22, gpsd JSON protocol 3.x). It connects to HOST:PORT, watches
// every device, and turns each line gpsd sends into a typed report (live/gpsd_decoder.hpp).
//
// It never gives up and never blocks longer than asked: poll(timeout) returns what arrived
// within the timeout (as soon as anything did). When gpsd is not there or goes away, it tries
// again after a back-off that starts at `initial_backoff`, grows by `backoff_factor` with every
// failure up to `max_backoff`, and starts again from `initial_backoff` once a connection has
// delivered a line. Each attempt and loss is reported as a GpsdLink, so the back-off is visible.
//
// Built only with libgps (USVPLAN_WITH_GPSD; the macro USVPLAN_HAVE_GPSD says it is in).
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "usvplan/live/gpsd_decoder.hpp"
#include "usvplan/live/reports.hpp"

namespace usvplan::live {

struct GpsdClientOptions {
  std::string host{"127.0.0.1"};
  std::string port{"2947"};
  double initial_backoff{0.5};  ///< s before the first retry
  double backoff_factor{2.0};   ///< each further failure multiplies the wait by this
  double max_backoff{10.0};     ///< s, the cap
  double connect_timeout{2.0};  ///< s, the most one connection attempt may take (also bounded by poll's timeout)
  GpsdDecoderOptions decoder;
  /// The clock of utc_received and GpsdLink::utc (default: the system clock). Back-off waits
  /// use the steady clock whatever this is.
  std::function<UtcSeconds()> clock;
};

/// Parses "HOST:PORT", "[IPv6]:PORT" or "HOST" (port 2947) into the options' host and port.
/// Throws usvplan::InputError naming `option` for anything else.
void parseGpsdAddress(const std::string& text, GpsdClientOptions& options, const std::string& option = "--gpsd");

class GpsdClient {
 public:
  explicit GpsdClient(GpsdClientOptions options);
  ~GpsdClient();
  GpsdClient(const GpsdClient&) = delete;
  GpsdClient& operator=(const GpsdClient&) = delete;

  /// Connects if it is time to, then returns the reports that arrive within `timeout` (all the
  /// complete lines already received, as soon as there is at least one), or none at the timeout.
  /// Never throws for anything gpsd or the network do.
  std::vector<GpsdReport> poll(std::chrono::milliseconds timeout);

  bool connected() const;
  /// Connection attempts so far.
  int attempts() const;
  /// The wait before the next attempt after one more failure, s.
  double nextBackoff() const;
  const GpsdClientOptions& options() const;

  /// Closes the connection (the next poll connects again, without back-off).
  void disconnect();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace usvplan::live
