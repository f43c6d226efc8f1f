// UDP: addresses, a datagram sent and received on loopback, bounded waits, clear errors.
#include <gtest/gtest.h>

#include <chrono>

#include "test_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/live/udp.hpp"

namespace {

using namespace usvplan;
using namespace usvplan::live;
using usvplan::test_support::refusal;

TEST(LiveUdp, ParsesUdpUrls) {
  const UdpEndpoint a = parseUdpUrl("udp://127.0.0.1:10110");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 10110);
  EXPECT_EQ(a.url(), "udp://127.0.0.1:10110");
  const UdpEndpoint b = parseUdpUrl("udp://[::1]:2000");
  EXPECT_EQ(b.host, "::1");
  EXPECT_EQ(b.url(), "udp://[::1]:2000");
  EXPECT_EQ(parseUdpUrl("udp://autopilot.local:2000").host, "autopilot.local");
  EXPECT_EQ(parseUdpUrl("localhost:5", "x", false, true).port, 5);
  EXPECT_EQ(parseUdpUrl("udp://0.0.0.0:0", "--listen", true).port, 0);
}

TEST(LiveUdp, RefusesBadAddressesAsInputErrors) {
  const auto r = [](const char* text) { return refusal([&] { parseUdpUrl(text, "--autopilot"); }); };
  EXPECT_EQ(r("tcp://1.2.3.4:5"), "--autopilot: 'tcp://1.2.3.4:5' is not udp://HOST:PORT: scheme 'tcp', not udp");
  EXPECT_EQ(r("1.2.3.4:5"), "--autopilot: '1.2.3.4:5' is not udp://HOST:PORT: no udp:// scheme");
  EXPECT_EQ(r("udp://1.2.3.4"), "--autopilot: 'udp://1.2.3.4' is not udp://HOST:PORT: no :PORT");
  EXPECT_EQ(r("udp://:5"), "--autopilot: 'udp://:5' is not udp://HOST:PORT: no host");
  EXPECT_EQ(r("udp://h:0"), "--autopilot: 'udp://h:0' is not udp://HOST:PORT: port 0 is not in 1-65535");
  EXPECT_EQ(r("udp://h:65536"), "--autopilot: 'udp://h:65536' is not udp://HOST:PORT: port 65536 is not in 1-65535");
  EXPECT_EQ(r("udp://h:12x"), "--autopilot: 'udp://h:12x' is not udp://HOST:PORT: port '12x' is not a number");
  EXPECT_EQ(r("udp://::1:5"), "--autopilot: 'udp://::1:5' is not udp://HOST:PORT: an IPv6 address must be in brackets, [::1]:PORT");
  EXPECT_EQ(r("udp://[::1:5"), "--autopilot: 'udp://[::1:5' is not udp://HOST:PORT: an IPv6 address without its closing ']'");
  EXPECT_EQ(r("udp://a b:5"), "--autopilot: 'udp://a b:5' is not udp://HOST:PORT: the host has a character ' ' no host name has");
}

TEST(LiveUdp, SendsAndReceivesOnLoopbackWithoutBlocking) {
  UdpReceiver rx(parseUdpUrl("udp://127.0.0.1:0", "test", true));
  ASSERT_NE(rx.port(), 0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(rx.receive());  // nothing yet, and no wait
  EXPECT_FALSE(rx.receive(std::chrono::milliseconds{50}));
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(waited, std::chrono::milliseconds{45});
  EXPECT_LT(waited, std::chrono::milliseconds{1000});
  UdpSender tx(UdpEndpoint{"127.0.0.1", rx.port()});
  EXPECT_TRUE(tx.send("$PUSVS,1.00,0.00,A,120000.00*00\r\n"));
  EXPECT_TRUE(tx.send(""));
  const auto got = rx.receive(std::chrono::milliseconds{1000});
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, "$PUSVS,1.00,0.00,A,120000.00*00\r\n");
  const auto empty = rx.receive(std::chrono::milliseconds{1000});
  ASSERT_TRUE(empty);
  EXPECT_EQ(*empty, "");
  // Nobody listening: the datagram is lost, not an error.
  UdpSender nowhere(UdpEndpoint{"127.0.0.1", rx.port()});
  UdpReceiver moved = std::move(rx);
  EXPECT_NO_THROW(nowhere.send("x"));
  EXPECT_TRUE(moved.receive(std::chrono::milliseconds{1000}));
}

TEST(LiveUdp, SocketFailuresAreClearErrors) {
  UdpReceiver first(parseUdpUrl("udp://127.0.0.1:0", "test", true));
  try {
    UdpReceiver second(UdpEndpoint{"127.0.0.1", first.port()});
    FAIL() << "bound a port twice";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "udp: bind udp://127.0.0.1:" + std::to_string(first.port()) + ": Address already in use");
  }
  EXPECT_THROW(UdpSender(UdpEndpoint{"no-such-host.invalid", 9}), Error);
  UdpSender tx(UdpEndpoint{"127.0.0.1", first.port()});
  EXPECT_THROW(tx.send(std::string(70000, 'x')), Error);  // longer than any datagram
}

}  // namespace
