#pragma once
// gpsd's JSON lines (gpsd JSON protocol, "proto_major" 3, as gpsd 3.22 sends them to a
// ?WATCH={"enable":true,"json":true} client, AIS unscaled) → typed reports (live/reports.hpp),
// read with gpsd's own client library (libgps's gps_unpack). The same decoder serves the live
// client and the replay of a log: a report is a pure function of its line, its arrival time
// and, for OwnFix::heading, the ATT lines decoded before it.
//
// Built only with libgps (USVPLAN_WITH_GPSD; the macro USVPLAN_HAVE_GPSD says it is in).
#include <memory>
#include <string_view>

#include "usvplan/live/reports.hpp"

namespace usvplan::live {

struct GpsdDecoderOptions {
  /// An ATT heading is attached to the fixes that arrive at most this long after it, s.
  double heading_max_age{2.0};
};

class GpsdDecoder {
 public:
  explicit GpsdDecoder(GpsdDecoderOptions options = {});
  ~GpsdDecoder();
  GpsdDecoder(GpsdDecoder&&) noexcept;
  GpsdDecoder& operator=(GpsdDecoder&&) noexcept;
  GpsdDecoder(const GpsdDecoder&) = delete;
  GpsdDecoder& operator=(const GpsdDecoder&) = delete;

  /// One line as gpsd sent it (a trailing "\r\n" is ignored) that arrived at `utc_received`.
  /// Never throws for odd input: what cannot be read becomes a GpsdOther with a note.
  GpsdReport decode(std::string_view json_line, UtcSeconds utc_received);

  /// Forgets the last heading (a new connection, a new replay).
  void reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace usvplan::live
