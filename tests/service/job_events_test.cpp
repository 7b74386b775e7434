#include "server/service/job_events.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

namespace luxbound::service {
namespace {

using Wait = JobEvents::Subscription::Wait;

luxbound::v1::Job job_in(luxbound::v1::Job::State state) {
  luxbound::v1::Job job;
  job.set_name("jobs/0123456789abcdef");
  job.set_state(state);
  return job;
}

TEST(JobEvents, SubscribersSeeLaterPublicationsOnly) {
  JobEvents events;
  events.publish("a", job_in(luxbound::v1::Job::QUEUED));  // nobody listens yet
  JobEvents::Subscription sub = events.subscribe("a");
  luxbound::v1::Job job;
  EXPECT_EQ(sub.wait(absl::Milliseconds(10), &job), Wait::kTimeout);
  events.publish("b", job_in(luxbound::v1::Job::RUNNING));  // another job
  EXPECT_EQ(sub.wait(absl::Milliseconds(10), &job), Wait::kTimeout);
  events.publish("a", job_in(luxbound::v1::Job::RUNNING));
  ASSERT_EQ(sub.wait(absl::Milliseconds(10), &job), Wait::kEvent);
  EXPECT_EQ(job.state(), luxbound::v1::Job::RUNNING);
  EXPECT_EQ(sub.wait(absl::Milliseconds(10), &job), Wait::kTimeout);  // nothing newer
}

TEST(JobEvents, ASlowSubscriberGetsTheLatestState) {
  JobEvents events;
  JobEvents::Subscription sub = events.subscribe("a");
  events.publish("a", job_in(luxbound::v1::Job::RUNNING));
  events.publish("a", job_in(luxbound::v1::Job::SUCCEEDED));
  luxbound::v1::Job job;
  ASSERT_EQ(sub.wait(absl::Milliseconds(10), &job), Wait::kEvent);
  EXPECT_EQ(job.state(), luxbound::v1::Job::SUCCEEDED);
}

TEST(JobEvents, CloseWakesWaitersAndLaterSubscribers) {
  JobEvents events;
  JobEvents::Subscription sub = events.subscribe("a");
  std::thread closer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    events.close();
  });
  luxbound::v1::Job job;
  EXPECT_EQ(sub.wait(absl::Seconds(30), &job), Wait::kClosed);
  closer.join();
  EXPECT_EQ(events.subscribe("b").wait(absl::Seconds(30), &job), Wait::kClosed);
}

TEST(JobEvents, PollAnswersAtOnceWithWhatIsNew) {
  JobEvents events;
  JobEvents::Subscription sub = events.subscribe("a");
  luxbound::v1::Job job;
  EXPECT_EQ(sub.poll(&job), Wait::kTimeout);
  events.publish("a", job_in(luxbound::v1::Job::RUNNING));
  events.close();
  ASSERT_EQ(sub.poll(&job), Wait::kEvent);  // the event before the close first
  EXPECT_EQ(job.state(), luxbound::v1::Job::RUNNING);
  EXPECT_EQ(sub.poll(&job), Wait::kClosed);
}

TEST(JobEvents, TheListenerHearsOfEveryPublicationAndTheClose) {
  JobEvents events;
  std::vector<std::string> heard;
  events.set_listener([&](std::string_view id) { heard.emplace_back(id); });
  events.publish("a", job_in(luxbound::v1::Job::RUNNING));  // nobody watches "a": not heard
  JobEvents::Subscription sub = events.subscribe("a");
  events.publish("a", job_in(luxbound::v1::Job::RUNNING));
  events.close();
  events.set_listener(nullptr);
  events.publish("a", job_in(luxbound::v1::Job::SUCCEEDED));
  EXPECT_EQ(heard, (std::vector<std::string>{"a", ""}));
}

}  // namespace
}  // namespace luxbound::service
