// Round trips through the DDS wrapper: a daemon side and a client side, each with its own
// participant. Each test uses a domain of its own, --insecure: these test the wrapper in one
// process on loopback, not DDS Security (tests/integration/test_daemon_security.py does).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "hal/dds/DdsCommandChannel.hpp"
#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsMachineClient.hpp"
#include "hal/dds/DdsSecurity.hpp"
#include "hal/dds/DdsStatusPublisher.hpp"
#include "hal/dds/DdsStatusReader.hpp"
#include "nurbsd.h"
#include "tests/hal/dds/DdsTestDaemon.hpp"

namespace nurbsd::hal {
namespace {

using namespace std::chrono_literals;

// Other test runs on this host (other checkouts) may use the same domain ids: a discovery tag of
// this process keeps them apart. Set before the first participant reads the configuration.
const bool discovery_tagged = [] {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  const std::string tag = "<Discovery><Tag>nurbsd-unit-" + std::to_string(::getpid()) + "</Tag></Discovery>";
  return ::setenv("CYCLONEDDS_URI", (uri && *uri ? std::string(uri) + "," + tag : tag).c_str(), 1) == 0;
}();

Verdict echo(const CommandSample& c) { return {c.verb != "refuse", c.verb + "(" + c.argument + ") from " + c.client}; }

TEST(DdsChannel, CommandRoundTripCarriesTheIdAndTheVerdict) {
  constexpr dds_domainid_t domain = 11;
  DdsTestDaemon daemon(domain, "mill", echo);
  DdsDomain dds(domain, DdsSecurity::insecure());
  DdsMachineClient client(dds, "mill", "test-client");
  ASSERT_TRUE(client.wait_for_daemon(20s));
  const auto accepted = client.request("load", "part.ngc", 10s);
  ASSERT_TRUE(accepted);
  EXPECT_TRUE(accepted->accepted);
  EXPECT_EQ(accepted->machine, "mill");
  EXPECT_EQ(accepted->message, "load(part.ngc) from test-client");
  const auto refused = client.request("refuse", "", 10s);
  ASSERT_TRUE(refused);
  EXPECT_FALSE(refused->accepted);
  EXPECT_EQ(refused->id, accepted->id + 1);
}

TEST(DdsChannel, EveryCommandGetsExactlyOneReply) {
  constexpr dds_domainid_t domain = 12;
  std::atomic<int> handled{0};
  DdsTestDaemon daemon(domain, "mill", [&](const CommandSample& c) {
    ++handled;
    return Verdict{true, std::to_string(c.id)};
  });
  DdsDomain dds(domain, DdsSecurity::insecure());
  DdsMachineClient client(dds, "mill", "test-client");
  ASSERT_TRUE(client.wait_for_daemon(20s));
  std::set<std::uint64_t> ids;
  for (int i = 0; i < 50; ++i) {
    const auto reply = client.request("start", "", 10s);
    ASSERT_TRUE(reply) << i;
    EXPECT_EQ(reply->message, std::to_string(reply->id));
    ids.insert(reply->id);
  }
  EXPECT_EQ(ids.size(), 50u);
  EXPECT_EQ(handled.load(), 50);
}

TEST(DdsChannel, ADaemonAnswersOnlyItsOwnMachine) {
  constexpr dds_domainid_t domain = 13;
  std::atomic<int> mill_handled{0};
  std::atomic<int> lathe_handled{0};
  DdsTestDaemon mill(domain, "mill", [&](const CommandSample&) { return Verdict{true, "mill " + std::to_string(++mill_handled)}; });
  DdsTestDaemon lathe(domain, "lathe", [&](const CommandSample&) { return Verdict{true, "lathe " + std::to_string(++lathe_handled)}; });
  DdsDomain dds(domain, DdsSecurity::insecure());
  DdsMachineClient to_lathe(dds, "lathe", "test-client");
  DdsMachineClient to_mill(dds, "mill", "test-client");
  ASSERT_TRUE(to_lathe.wait_for_daemon(20s));
  ASSERT_TRUE(to_mill.wait_for_daemon(20s));
  for (int i = 1; i <= 3; ++i) {
    const auto reply = to_lathe.request("start", "", 10s);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->message, "lathe " + std::to_string(i));
  }
  const auto reply = to_mill.request("start", "", 10s);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->message, "mill 1");
  EXPECT_EQ(lathe_handled.load(), 3);
  EXPECT_EQ(mill_handled.load(), 1);
}

// Writes a raw sample, bypassing the client's own checks, and waits for its reply.
std::optional<std::pair<bool, std::string>> raw_round_trip(const DdsDomain& dds, const nurbsd_v2_Command& command) {
  const DdsEntity writer(dds.make_command_writer(command.machine));
  const DdsEntity reader(dds.make_reply_reader({command.machine}));
  for (int i = 0; i < 2000; ++i) {
    dds_publication_matched_status_t matched{};
    dds_get_publication_matched_status(writer.get(), &matched);
    if (matched.current_count > 0) break;
    std::this_thread::sleep_for(10ms);
  }
  dds_write(writer.get(), &command);
  for (int i = 0; i < 2000; ++i) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info[1];
    if (dds_take(reader.get(), samples, info, 1, 1) == 1) {
      const auto& reply = *static_cast<const nurbsd_v2_Reply*>(samples[0]);
      std::optional<std::pair<bool, std::string>> result;
      if (info[0].valid_data && reply.id == command.id) result = std::pair{reply.accepted, std::string(reply.message)};
      dds_return_loan(reader.get(), samples, 1);
      if (result) return result;
    }
    std::this_thread::sleep_for(10ms);
  }
  return std::nullopt;
}

TEST(DdsChannel, MalformedCommandsAreRefusedWithoutReachingTheHandler) {
  constexpr dds_domainid_t domain = 14;
  std::atomic<int> handled{0};
  DdsTestDaemon daemon(domain, "mill", [&](const CommandSample&) {
    ++handled;
    return Verdict{true, "ok"};
  });
  DdsDomain dds(domain, DdsSecurity::insecure());
  DdsMachineClient client(dds, "mill", "test-client");
  ASSERT_TRUE(client.wait_for_daemon(20s));

  // The bounds themselves are the type's (string<N>): a longer string cannot be written at all.
  nurbsd_v2_Command control{"mill", 7002, "lo\nad", "", "raw", 0};
  const auto control_reply = raw_round_trip(dds, control);
  ASSERT_TRUE(control_reply);
  EXPECT_FALSE(control_reply->first);
  EXPECT_EQ(control_reply->second, "malformed command: verb holds control character 0x0a at byte 2");
  nurbsd_v2_Command escape{"mill", 7003, "load", "a\x1b[2Jb", "raw", 0};
  const auto escape_reply = raw_round_trip(dds, escape);
  ASSERT_TRUE(escape_reply);
  EXPECT_EQ(escape_reply->second, "malformed command: argument holds control character 0x1b at byte 1");
  EXPECT_EQ(handled.load(), 0);
}

TEST(DdsChannel, StatusArrivesWhole) {
  constexpr dds_domainid_t domain = 15;
  DdsDomain daemon_side(domain, DdsSecurity::insecure());
  DdsStatusPublisher publisher(daemon_side, "mill");
  StatusSample sent;
  sent.machine = "ignored: the publisher's machine is used";
  sent.state = "running";
  sent.program = "cell/part.ngc";
  sent.line = 42;
  sent.progress = 0.25;
  sent.position = {1.5, -2.5, 3.25};
  sent.joints = {10.0, 20.0, 30.0, 40.0, 50.0, 60.0};
  sent.feed_mm_s = 120.5;
  sent.feed_override = 1.5;
  sent.cycles = 123456789012ULL;
  sent.overruns = 3;
  sent.max_cycle_us = 87.5;
  sent.error = "line 1\nline 2";  // control characters are flattened before sending
  ASSERT_EQ(publisher.publish(sent), "");

  DdsDomain client_side(domain, DdsSecurity::insecure());
  DdsStatusReader reader(client_side, {"*"});  // joins late: transient-local delivers the last status
  std::optional<StatusSample> got;
  for (int i = 0; i < 200 && !got; ++i) {
    for (auto& r : reader.take(100ms)) got = r.status;
  }
  ASSERT_TRUE(got);
  EXPECT_EQ(got->machine, "mill");
  EXPECT_EQ(got->state, "running");
  EXPECT_EQ(got->program, "cell/part.ngc");
  EXPECT_EQ(got->line, 42);
  EXPECT_EQ(got->progress, 0.25);
  EXPECT_EQ(got->position, sent.position);
  EXPECT_EQ(got->joints, sent.joints);
  EXPECT_EQ(got->feed_mm_s, 120.5);
  EXPECT_EQ(got->feed_override, 1.5);
  EXPECT_EQ(got->cycles, 123456789012ULL);
  EXPECT_EQ(got->overruns, 3u);
  EXPECT_EQ(got->max_cycle_us, 87.5);
  EXPECT_EQ(got->error, "line 1 line 2");
}

TEST(DdsChannel, StatusWithNonFiniteNumbersIsNotPublished) {
  DdsDomain dds(16, DdsSecurity::insecure());
  DdsStatusPublisher publisher(dds, "mill");
  StatusSample s;
  s.state = "running";
  s.progress = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(publisher.publish(s), "progress is not a finite number");
  s.progress = 0.5;
  s.joints = {0.0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(publisher.publish(s), "joints[1] is not a finite number");
}

TEST(DdsChannel, NoDaemonMeansNoMatch) {
  DdsDomain dds(17, DdsSecurity::insecure());
  DdsMachineClient client(dds, "nobody", "test-client");
  EXPECT_FALSE(client.wait_for_daemon(300ms));
  EXPECT_FALSE(client.last_status());
}

}  // namespace
}  // namespace nurbsd::hal
