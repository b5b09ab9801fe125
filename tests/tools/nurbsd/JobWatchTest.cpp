// How `nurbsctl run` tells the end of its job from the status stream.
#include "tools/nurbsctl/JobWatch.hpp"

#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

namespace nurbsd::ctl {
namespace {

std::vector<hal::StatusSample> states(std::initializer_list<const char*> names) {
  std::vector<hal::StatusSample> batch;
  double progress = 0.0;
  for (const char* name : names) {
    hal::StatusSample s;
    s.state = name;
    s.progress = progress += 0.25;
    batch.push_back(s);
  }
  return batch;
}

TEST(JobWatch, APreviousJobsEndIsNotThisJobsEnd) {
  JobWatch watch;
  EXPECT_FALSE(watch.feed(states({"done", "loaded"})));
  EXPECT_FALSE(watch.started());
  EXPECT_FALSE(watch.feed(states({"aborted"})));
}

TEST(JobWatch, TheFirstEndAfterRunningIsTheEnd) {
  JobWatch watch;
  EXPECT_FALSE(watch.feed(states({"loaded", "running"})));
  EXPECT_TRUE(watch.started());
  EXPECT_FALSE(watch.feed(states({"running", "paused", "running"})));
  const auto end = watch.feed(states({"running", "fault", "idle"}));
  ASSERT_TRUE(end);
  EXPECT_EQ(end->state, "fault");
  EXPECT_DOUBLE_EQ(end->progress, 0.5);
}

TEST(JobWatch, AJobThatRunsAndEndsWithinOneBatchEnds) {
  JobWatch watch;
  const auto end = watch.feed(states({"done", "loaded", "running", "done", "done"}));
  ASSERT_TRUE(end);
  EXPECT_EQ(end->state, "done");
  EXPECT_DOUBLE_EQ(end->progress, 1.0);  // the fourth sample, not the stale first one
}

}  // namespace
}  // namespace nurbsd::ctl
