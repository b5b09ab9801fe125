// The held jog's lease against a stand-in daemon that counts keep-alives. Bounds are loose (a loaded
// machine delays threads); each case has a clear side: alive while renewed, silent once not.
#include "tools/nurbsd-web/JogHold.hpp"

#include <atomic>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

namespace nurbsd::web {
namespace {

using namespace std::chrono_literals;

struct Daemon {
  std::atomic<int> first{0}, keep_alives{0};
  std::atomic<bool> refuse{false};
  std::mutex mutex;
  std::string last;

  JogHold::Send send() {
    return [this](const std::string&, const std::string& argument, bool keep_alive) {
      (keep_alive ? keep_alives : first)++;
      std::lock_guard lock(mutex);
      last = argument;
      if (refuse.load()) return RelayResult{true, false, "jog: at the soft limit"};
      return RelayResult{true, true, "now jogging"};
    };
  }
};

// Keep-alives stop: none within `quiet` after waiting `settle`.
bool falls_silent(Daemon& d, std::chrono::milliseconds settle = 1500ms, std::chrono::milliseconds quiet = 300ms) {
  std::this_thread::sleep_for(settle);
  const int before = d.keep_alives.load();
  std::this_thread::sleep_for(quiet);
  return d.keep_alives.load() == before;
}

TEST(JogHold, KeepsTheJogAliveWhileRenewedAndStopsWhenTheLeaseLapses) {
  Daemon d;
  JogHold hold(d.send(), {400ms, 20ms});
  ASSERT_TRUE(hold.press("m", "X 20").accepted);
  EXPECT_EQ(d.first.load(), 1);
  const auto until = std::chrono::steady_clock::now() + 800ms;
  while (std::chrono::steady_clock::now() < until) {
    ASSERT_TRUE(hold.renew("m", "X 20").accepted);
    std::this_thread::sleep_for(10ms);
  }
  // 800 ms held (two leases): keep-alives throughout, at most one per 20 ms.
  const int held = d.keep_alives.load();
  EXPECT_GE(held, 5);
  EXPECT_LE(held, 800 / 20 + 1);
  EXPECT_TRUE(falls_silent(d));
  EXPECT_EQ(d.first.load(), 1);  // a lapsed hold is never restarted
  const RelayResult late = hold.renew("m", "X 20");
  EXPECT_FALSE(late.accepted);
  EXPECT_NE(late.message.find("lapsed"), std::string::npos) << late.message;
}

TEST(JogHold, ReleaseStopsTheKeepAlivesAtOnce) {
  Daemon d;
  JogHold hold(d.send(), {5000ms, 20ms});
  ASSERT_TRUE(hold.press("m", "Y -5").accepted);
  std::this_thread::sleep_for(100ms);
  hold.release("m");
  EXPECT_TRUE(falls_silent(d, 100ms));
  EXPECT_EQ(hold.renew("m", "Y -5").message, "released");
}

TEST(JogHold, TheDaemonsFirstRefusalEndsTheHold) {
  Daemon d;
  JogHold hold(d.send(), {5000ms, 20ms});
  ASSERT_TRUE(hold.press("m", "Z 5").accepted);
  d.refuse.store(true);
  EXPECT_TRUE(falls_silent(d, 300ms));
  const RelayResult renewed = hold.renew("m", "Z 5");
  EXPECT_FALSE(renewed.accepted);
  EXPECT_EQ(renewed.message, "jog: at the soft limit");
}

TEST(JogHold, ARefusedPressHoldsNothing) {
  Daemon d;
  d.refuse.store(true);
  JogHold hold(d.send(), {5000ms, 20ms});
  EXPECT_FALSE(hold.press("m", "X 20").accepted);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(d.keep_alives.load(), 0);
  EXPECT_FALSE(hold.renew("m", "X 20").accepted);
}

TEST(JogHold, OneHoldPerMachine) {
  Daemon d;
  JogHold hold(d.send(), {5000ms, 20ms});
  ASSERT_TRUE(hold.press("m", "X 20").accepted);
  const RelayResult other = hold.press("m", "Y 20");
  EXPECT_FALSE(other.accepted);
  EXPECT_NE(other.message.find("is held"), std::string::npos) << other.message;
  EXPECT_EQ(d.first.load(), 1);  // the second never reached the daemon
  EXPECT_TRUE(hold.press("n", "Y 20").accepted);  // another machine's is its own
  hold.release("m");
  hold.release("n");
}

}  // namespace
}  // namespace nurbsd::web
