// The behaviour every JobStore shares, run against each store: SQLite in a temporary data
// directory and PostgreSQL on a server the test starts itself (postgres_test_server.h):
// durability across reopening, request_id deduplication, paging and filters, claiming,
// cancellation, deletion, retention, recovery, tenants and quotas. Store-specific behaviour
// is in sqlite_job_store_test.cpp and postgres_job_store_test.cpp.
#include "server/service/job_store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "service/job_store_backends.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const absl::Time kT0 = absl::FromUnixSeconds(1700000000);

class JobStoreTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    std::string why;
    backend_ = testing::make_store_backend(GetParam(), &why);
    if (backend_ == nullptr) {
      if (testing::store_backend_missing(GetParam())) GTEST_SKIP() << why;
      FAIL() << why;
    }
  }

  // The store, opened again on the same data each call (close the previous one first:
  // SQLite allows one at a time).
  std::unique_ptr<JobStore> open_store() {
    absl::StatusOr<std::unique_ptr<JobStore>> store = backend_->open();
    EXPECT_TRUE(store.ok()) << store.status();
    return store.ok() ? *std::move(store) : nullptr;
  }

  std::unique_ptr<testing::StoreBackend> backend_;
};

INSTANTIATE_TEST_SUITE_P(Stores, JobStoreTest, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& param_info) { return param_info.param; });

NewJob new_job(const std::string& scene, const std::string& request_id = "") {
  NewJob job;
  job.request_id = request_id;
  job.fingerprint = "fp-" + scene;
  job.scene_name = "scene " + scene;
  job.targets_summary.set_max_relative_width(0.1);
  job.input = {scene, "targets of " + scene};
  job.create_time = kT0;
  return job;
}

std::string create(JobStore& store, const std::string& scene, const std::string& request_id = "") {
  absl::StatusOr<CreatedJob> created = store.create(new_job(scene, request_id));
  EXPECT_TRUE(created.ok()) << created.status();
  return created.ok() ? created->job.id : "";
}

std::vector<std::string> ids(const JobPage& page) {
  std::vector<std::string> out;
  for (const JobRecord& r : page.jobs) out.push_back(r.id);
  return out;
}

TEST_P(JobStoreTest, CreatedJobsAreQueuedWithTheirInput) {
  auto store = open_store();
  absl::StatusOr<CreatedJob> created = store->create(new_job("a"));
  ASSERT_TRUE(created.ok()) << created.status();
  EXPECT_TRUE(created->created);
  EXPECT_EQ(created->job.id.size(), 16u);
  EXPECT_EQ(created->job.state, Job::QUEUED);

  absl::StatusOr<JobRecord> got = store->get(created->job.id);
  ASSERT_TRUE(got.ok()) << got.status();
  EXPECT_EQ(got->state, Job::QUEUED);
  EXPECT_EQ(got->scene_name, "scene a");
  EXPECT_EQ(got->create_time, kT0);
  EXPECT_EQ(got->targets_summary.max_relative_width(), 0.1);
  EXPECT_FALSE(got->start_time.has_value());
  EXPECT_FALSE(got->progress.has_value());
  absl::StatusOr<JobInput> input = store->get_input(created->job.id);
  ASSERT_TRUE(input.ok());
  EXPECT_EQ(input->scene, "a");
  EXPECT_EQ(input->targets, "targets of a");
}

TEST_P(JobStoreTest, EverythingSurvivesReopening) {
  std::string queued, done;
  {
    auto store = open_store();
    queued = create(*store, "queued");
    done = create(*store, "done");
    absl::StatusOr<std::optional<ClaimedJob>> claimed = testing::claim(*store, kT0);
    ASSERT_TRUE(claimed.ok() && claimed->has_value());
    ASSERT_EQ((*claimed)->job.id, queued);  // oldest first
    testing::requeue_run(*store, queued).IgnoreError();
    claimed = testing::claim(*store, kT0);  // `queued` again: it is still the oldest
    claimed = testing::claim(*store, kT0);
    ASSERT_TRUE(claimed.ok() && claimed->has_value());
    ASSERT_EQ((*claimed)->job.id, done);
    luxbound::v1::JobProgress progress;
    progress.set_elements(42);
    JobOutcome outcome{Job::SUCCEEDED, "result bytes", absl::OkStatus(), progress, kT0, "elements"};
    ASSERT_TRUE(testing::finish_run(*store, done, outcome).ok());
  }
  auto store = open_store();
  absl::StatusOr<JobRecord> done_record = store->get(done);
  ASSERT_TRUE(done_record.ok());
  EXPECT_EQ(done_record->state, Job::SUCCEEDED);
  ASSERT_TRUE(done_record->progress.has_value());
  EXPECT_EQ(done_record->progress->elements(), 42);
  EXPECT_EQ(done_record->end_time, kT0);
  absl::StatusOr<std::string> result = store->get_result(done);
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(*result, "result bytes");
  absl::StatusOr<JobRecord> queued_record = store->get(queued);
  ASSERT_TRUE(queued_record.ok());
  EXPECT_EQ(queued_record->state, Job::RUNNING);  // claimed again before the close
}

TEST_P(JobStoreTest, RequestIdDeduplicates) {
  auto store = open_store();
  absl::StatusOr<CreatedJob> first = store->create(new_job("a", "req-1"));
  ASSERT_TRUE(first.ok());
  absl::StatusOr<CreatedJob> again = store->create(new_job("a", "req-1"));
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_FALSE(again->created);
  EXPECT_EQ(again->job.id, first->job.id);
  EXPECT_EQ(again->job.request_id, "req-1");

  absl::StatusOr<CreatedJob> other = store->create(new_job("b", "req-1"));
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.status().code(), absl::StatusCode::kAlreadyExists);

  // Without a request_id nothing is deduplicated.
  EXPECT_NE(create(*store, "a"), create(*store, "a"));
  absl::StatusOr<JobPage> all = store->list({});
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->jobs.size(), 3u);
}

TEST_P(JobStoreTest, ListPagesInSubmissionOrderAndFiltersByState) {
  auto store = open_store();
  std::vector<std::string> all;
  for (int i = 0; i < 7; ++i) all.push_back(create(*store, absl::StrCat("s", i)));
  // all[0] and all[1] run; all[1] is then cancelled (cancel_requested) and all[2] cancelled.
  ASSERT_TRUE(testing::claim(*store, kT0).ok());
  ASSERT_TRUE(testing::claim(*store, kT0).ok());
  ASSERT_TRUE(store->request_cancel(all[2], kT0).ok());

  std::vector<std::string> paged;
  ListQuery query;
  query.limit = 3;
  int pages = 0;
  for (;;) {
    absl::StatusOr<JobPage> page = store->list(query);
    ASSERT_TRUE(page.ok()) << page.status();
    ++pages;
    for (const std::string& id : ids(*page)) paged.push_back(id);
    if (!page->next_position) break;
    query.after_position = *page->next_position;
  }
  EXPECT_EQ(pages, 3);
  EXPECT_EQ(paged, all);

  ListQuery running;
  running.states = {Job::RUNNING};
  absl::StatusOr<JobPage> page = store->list(running);
  ASSERT_TRUE(page.ok());
  EXPECT_THAT(ids(*page), ElementsAre(all[0], all[1]));
  ListQuery two_states;
  two_states.states = {Job::CANCELLED, Job::RUNNING};
  two_states.limit = 2;
  page = store->list(two_states);
  ASSERT_TRUE(page.ok());
  EXPECT_THAT(ids(*page), ElementsAre(all[0], all[1]));
  ASSERT_TRUE(page->next_position.has_value());
  two_states.after_position = *page->next_position;
  page = store->list(two_states);
  ASSERT_TRUE(page.ok());
  EXPECT_THAT(ids(*page), ElementsAre(all[2]));
  EXPECT_FALSE(page->next_position.has_value());
}

TEST_P(JobStoreTest, ClaimTakesTheOldestQueuedJobOnce) {
  auto store = open_store();
  const std::string a = create(*store, "a"), b = create(*store, "b");
  absl::StatusOr<std::optional<ClaimedJob>> first = testing::claim(*store, kT0 + absl::Seconds(1));
  ASSERT_TRUE(first.ok() && first->has_value());
  EXPECT_EQ((*first)->job.id, a);
  EXPECT_EQ((*first)->job.state, Job::RUNNING);
  EXPECT_EQ((*first)->job.attempts, 1);
  EXPECT_EQ((*first)->job.start_time, kT0 + absl::Seconds(1));
  EXPECT_EQ((*first)->input.scene, "a");
  absl::StatusOr<std::optional<ClaimedJob>> second = testing::claim(*store, kT0);
  ASSERT_TRUE(second.ok() && second->has_value());
  EXPECT_EQ((*second)->job.id, b);
  absl::StatusOr<std::optional<ClaimedJob>> none = testing::claim(*store, kT0);
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
}

TEST_P(JobStoreTest, ProgressAndOutcomesApplyToRunningJobsOnly) {
  auto store = open_store();
  const std::string id = create(*store, "a");
  luxbound::v1::JobProgress progress;
  progress.set_round(3);
  ASSERT_TRUE(testing::renew(*store, id, progress, kT0).ok());
  EXPECT_FALSE(store->get(id)->progress.has_value());  // QUEUED: ignored
  const JobOutcome failed{Job::FAILED, "", absl::InternalError("boom"), std::nullopt, kT0, ""};
  EXPECT_EQ(testing::finish_run(*store, id, failed).code(), absl::StatusCode::kFailedPrecondition);

  ASSERT_TRUE(testing::claim(*store, kT0).ok());
  ASSERT_TRUE(testing::renew(*store, id, progress, kT0).ok());
  EXPECT_EQ(store->get(id)->progress->round(), 3);
  EXPECT_EQ(store->get_result(id).status().code(), absl::StatusCode::kFailedPrecondition);
  ASSERT_TRUE(testing::finish_run(*store, id, failed).ok());
  absl::StatusOr<JobRecord> record = store->get(id);
  ASSERT_TRUE(record.ok());
  EXPECT_EQ(record->state, Job::FAILED);
  EXPECT_EQ(record->error, absl::InternalError("boom"));
  EXPECT_EQ(record->progress->round(), 3);  // kept: the outcome had none
  EXPECT_EQ(store->get_result(id).status().code(), absl::StatusCode::kFailedPrecondition);
}

TEST_P(JobStoreTest, CancelDependsOnTheState) {
  auto store = open_store();
  const std::string running = create(*store, "r"), queued = create(*store, "q");
  ASSERT_TRUE(testing::claim(*store, kT0).ok());

  absl::StatusOr<JobRecord> r = store->request_cancel(running, kT0);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->state, Job::RUNNING);
  EXPECT_TRUE(r->cancel_requested);
  absl::StatusOr<JobRecord> q = store->request_cancel(queued, kT0 + absl::Seconds(2));
  ASSERT_TRUE(q.ok());
  EXPECT_EQ(q->state, Job::CANCELLED);
  EXPECT_EQ(q->end_time, kT0 + absl::Seconds(2));
  EXPECT_TRUE(store->request_cancel(queued, kT0).ok());  // again: unchanged

  ASSERT_TRUE(
      testing::finish_run(*store, running, {Job::SUCCEEDED, "x", {}, std::nullopt, kT0, ""}).ok());
  EXPECT_EQ(store->request_cancel(running, kT0).status().code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(store->request_cancel("0000000000000000", kT0).status().code(),
            absl::StatusCode::kNotFound);
}

TEST_P(JobStoreTest, ASucceededJobKeepsItsResultAndSolution) {
  auto store = open_store();
  const std::string id = create(*store, "a");
  EXPECT_EQ(store->get_solution(id).status().code(), absl::StatusCode::kFailedPrecondition);
  ASSERT_TRUE(testing::claim(*store, kT0).ok());
  // Every byte value survives, NUL and high bytes included.
  const std::string result("r\0\xff\x01result", 10), solution("s\0\x80solution", 11);
  ASSERT_TRUE(
      testing::finish_run(*store, id, {Job::SUCCEEDED, result, {}, std::nullopt, kT0, solution})
          .ok());
  EXPECT_EQ(*store->get_result(id), result);
  EXPECT_EQ(*store->get_solution(id), solution);
  EXPECT_EQ(store->get_result("0000000000000000").status().code(), absl::StatusCode::kNotFound);
}

TEST_P(JobStoreTest, OnlyFinishedJobsCanBeRemoved) {
  auto store = open_store();
  const std::string id = create(*store, "a");
  EXPECT_EQ(store->remove(id).code(), absl::StatusCode::kFailedPrecondition);
  ASSERT_TRUE(store->request_cancel(id, kT0).ok());
  ASSERT_TRUE(store->remove(id).ok());
  EXPECT_EQ(store->get(id).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(store->get_input(id).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(store->remove(id).code(), absl::StatusCode::kNotFound);
}

TEST_P(JobStoreTest, RetentionRemovesJobsFinishedBeforeTheCutoff) {
  auto store = open_store();
  const std::string old_job = create(*store, "old"), new_job_id = create(*store, "new"),
                    queued = create(*store, "queued");
  ASSERT_TRUE(store->request_cancel(old_job, kT0).ok());
  ASSERT_TRUE(store->request_cancel(new_job_id, kT0 + absl::Hours(2)).ok());
  absl::StatusOr<int64_t> removed = store->remove_finished_before(kT0 + absl::Hours(1));
  ASSERT_TRUE(removed.ok()) << removed.status();
  EXPECT_EQ(*removed, 1);
  EXPECT_EQ(store->get(old_job).status().code(), absl::StatusCode::kNotFound);
  EXPECT_TRUE(store->get(new_job_id).ok());
  EXPECT_TRUE(store->get(queued).ok());  // unfinished jobs are never removed
}

TEST_P(JobStoreTest, RecoveryRequeuesRunningJobsAfterReopening) {
  std::string plain, cancelled, queued;
  {
    auto store = open_store();
    plain = create(*store, "plain");
    cancelled = create(*store, "cancelled");
    queued = create(*store, "queued");
    ASSERT_TRUE(testing::claim(*store, kT0).ok());
    ASSERT_TRUE(testing::claim(*store, kT0).ok());
    ASSERT_TRUE(store->request_cancel(cancelled, kT0).ok());
  }  // as if killed: two jobs left RUNNING
  auto store = open_store();
  absl::StatusOr<Recovery> recovery = store->requeue_expired(kT0 + absl::Minutes(1), 3);
  ASSERT_TRUE(recovery.ok()) << recovery.status();
  EXPECT_THAT(recovery->requeued, ElementsAre(plain));
  EXPECT_THAT(recovery->cancelled, ElementsAre(cancelled));
  EXPECT_TRUE(recovery->failed.empty());
  EXPECT_EQ(store->get(plain)->state, Job::QUEUED);
  EXPECT_EQ(store->get(plain)->crash_requeues, 1);
  EXPECT_EQ(store->get(cancelled)->state, Job::CANCELLED);
  EXPECT_EQ(store->get(queued)->state, Job::QUEUED);
  absl::StatusOr<std::optional<ClaimedJob>> again = testing::claim(*store, kT0);
  ASSERT_TRUE(again.ok() && again->has_value());
  EXPECT_EQ((*again)->job.id, plain);  // still the oldest
  EXPECT_EQ((*again)->job.attempts, 2);
}

TEST_P(JobStoreTest, AJobThatKeepsDyingWithTheServerFails) {
  auto store = open_store();
  const std::string id = create(*store, "poison");
  for (int restart = 0; restart < 3; ++restart) {
    ASSERT_TRUE(testing::claim(*store, kT0).ok());
    absl::StatusOr<Recovery> recovery = store->requeue_expired(kT0 + absl::Minutes(1), 3);
    ASSERT_TRUE(recovery.ok());
    EXPECT_THAT(recovery->requeued, ElementsAre(id));
  }
  ASSERT_TRUE(testing::claim(*store, kT0).ok());
  absl::StatusOr<Recovery> recovery = store->requeue_expired(kT0 + absl::Minutes(1), 3);
  ASSERT_TRUE(recovery.ok());
  EXPECT_THAT(recovery->failed, ElementsAre(id));
  absl::StatusOr<JobRecord> record = store->get(id);
  EXPECT_EQ(record->state, Job::FAILED);
  EXPECT_EQ(record->error.code(), absl::StatusCode::kAborted);
}

TEST_P(JobStoreTest, AClaimLeasesTheJobToItsReplicaUntilTheExpiry) {
  auto store = open_store();
  const std::string id = create(*store, "a");
  absl::StatusOr<std::optional<ClaimedJob>> claimed =
      store->claim_next(kT0, "replica-a", kT0 + absl::Seconds(30));
  ASSERT_TRUE(claimed.ok() && claimed->has_value()) << claimed.status();
  EXPECT_EQ((*claimed)->job.lease_replica, "replica-a");
  EXPECT_EQ((*claimed)->job.lease_expiry, kT0 + absl::Seconds(30));
  EXPECT_EQ((*claimed)->lease().attempt, 1);
  const RunLease run = (*claimed)->lease();

  // Not expired yet: nobody re-queues it.
  absl::StatusOr<Recovery> early = store->requeue_expired(kT0 + absl::Seconds(29), 3);
  ASSERT_TRUE(early.ok()) << early.status();
  EXPECT_TRUE(early->requeued.empty());
  // A heartbeat moves the expiry and stores the progress.
  luxbound::v1::JobProgress progress;
  progress.set_round(7);
  absl::StatusOr<LeaseRenewal> renewal =
      store->renew_lease(id, run, kT0 + absl::Seconds(60), progress);
  ASSERT_TRUE(renewal.ok()) << renewal.status();
  EXPECT_TRUE(renewal->held);
  EXPECT_FALSE(renewal->cancel_requested);
  EXPECT_EQ(store->get(id)->lease_expiry, kT0 + absl::Seconds(60));
  EXPECT_EQ(store->get(id)->progress->round(), 7);
  EXPECT_TRUE(store->requeue_expired(kT0 + absl::Seconds(59), 3)->requeued.empty());

  // Expired (its server died): any replica re-queues it, counted as a crash.
  absl::StatusOr<Recovery> late = store->requeue_expired(kT0 + absl::Seconds(61), 3);
  ASSERT_TRUE(late.ok()) << late.status();
  EXPECT_THAT(late->requeued, ElementsAre(id));
  absl::StatusOr<JobRecord> queued = store->get(id);
  EXPECT_EQ(queued->state, Job::QUEUED);
  EXPECT_EQ(queued->crash_requeues, 1);
  EXPECT_EQ(queued->lease_replica, "");
  EXPECT_FALSE(queued->lease_expiry.has_value());

  // The old run has lost it: its heartbeat says so and changes nothing, its outcome is refused.
  renewal = store->renew_lease(id, run, kT0 + absl::Seconds(90), progress);
  ASSERT_TRUE(renewal.ok());
  EXPECT_FALSE(renewal->held);
  claimed = store->claim_next(kT0 + absl::Seconds(62), "replica-b", kT0 + absl::Seconds(92));
  ASSERT_TRUE(claimed.ok() && claimed->has_value());
  EXPECT_EQ((*claimed)->lease().attempt, 2);
  const JobOutcome outcome{Job::SUCCEEDED, "r", {}, std::nullopt, kT0, ""};
  absl::Status stale = store->finish(id, run, outcome);
  EXPECT_EQ(stale.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(stale.message(), HasSubstr("RUNNING as attempt 2 on replica-b, not as attempt 1"));
  EXPECT_EQ(store->requeue(id, run).code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_FALSE(store->renew_lease(id, run, kT0, std::nullopt)->held);
  EXPECT_EQ(store->get(id)->lease_expiry, kT0 + absl::Seconds(92));
  // The new run ends it, once.
  ASSERT_TRUE(store->finish(id, (*claimed)->lease(), outcome).ok());
  EXPECT_EQ(store->get(id)->state, Job::SUCCEEDED);
  EXPECT_EQ(store->finish(id, (*claimed)->lease(), outcome).code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST_P(JobStoreTest, HeartbeatsTellTheRunAboutACancelRequest) {
  auto store = open_store();
  const std::string id = create(*store, "a");
  absl::StatusOr<std::optional<ClaimedJob>> claimed = testing::claim(*store, kT0);
  ASSERT_TRUE(claimed.ok() && claimed->has_value());
  ASSERT_TRUE(store->request_cancel(id, kT0).ok());  // on any replica
  absl::StatusOr<LeaseRenewal> renewal =
      store->renew_lease(id, (*claimed)->lease(), kT0 + absl::Seconds(30), std::nullopt);
  ASSERT_TRUE(renewal.ok());
  EXPECT_TRUE(renewal->held);
  EXPECT_TRUE(renewal->cancel_requested);
  // A shutdown's requeue gives the job back without counting a crash.
  ASSERT_TRUE(store->requeue(id, (*claimed)->lease()).ok());
  EXPECT_EQ(store->get(id)->crash_requeues, 0);
  EXPECT_EQ(store->get(id)->state, Job::QUEUED);
}

TEST_P(JobStoreTest, ConcurrentCreatesAndClaimsLoseNothing) {
  auto store = open_store();
  constexpr int kThreads = 4, kPerThread = 25;
  std::vector<std::thread> threads;
  std::mutex mu;
  std::set<std::string> created, claimed;
  int claims = 0;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kPerThread; ++i) {
        const std::string id = create(*store, absl::StrCat("t", t));
        absl::StatusOr<std::optional<ClaimedJob>> c = testing::claim(*store, kT0);
        std::lock_guard lock(mu);
        created.insert(id);
        if (c.ok() && c->has_value()) {
          claimed.insert((*c)->job.id);
          ++claims;
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(created.size(), size_t{kThreads * kPerThread});
  EXPECT_EQ(claims, kThreads * kPerThread);
  EXPECT_EQ(claimed, created);  // as many distinct jobs as claims: none claimed twice
  ListQuery running;
  running.states = {Job::RUNNING};
  running.limit = 1000;
  EXPECT_EQ(store->list(running)->jobs.size(), created.size());
}

NewJob tenant_job(const std::string& tenant, const std::string& scene,
                  const std::string& request_id = "") {
  NewJob job = new_job(scene, request_id);
  job.tenant = tenant;
  return job;
}

TEST_P(JobStoreTest, RequestIdsAreDeduplicatedPerTenant) {
  auto store = open_store();
  absl::StatusOr<CreatedJob> a = store->create(tenant_job("acme", "a", "r1"));
  absl::StatusOr<CreatedJob> b = store->create(tenant_job("globex", "b", "r1"));
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_TRUE(a->created);
  EXPECT_TRUE(b->created);  // another tenant's request_id is no conflict
  EXPECT_NE(a->job.id, b->job.id);
  absl::StatusOr<CreatedJob> again = store->create(tenant_job("acme", "a", "r1"));
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(again->created);
  EXPECT_EQ(again->job.id, a->job.id);
  EXPECT_EQ(again->job.tenant, "acme");
  EXPECT_EQ(store->create(tenant_job("globex", "other", "r1")).status().code(),
            absl::StatusCode::kAlreadyExists);
  absl::StatusOr<JobRecord> got = store->get(b->job.id);
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(got->tenant, "globex");
}

TEST_P(JobStoreTest, ListShowsOnlyTheTenantsJobs) {
  auto store = open_store();
  const std::string a1 = store->create(tenant_job("acme", "1"))->job.id;
  const std::string g1 = store->create(tenant_job("globex", "2"))->job.id;
  const std::string a2 = store->create(tenant_job("acme", "3"))->job.id;
  const std::string single = create(*store, "4");  // tenant ""
  ListQuery query;
  query.tenant = "acme";
  EXPECT_THAT(ids(*store->list(query)), ElementsAre(a1, a2));
  query.tenant = "globex";
  EXPECT_THAT(ids(*store->list(query)), ElementsAre(g1));
  query.tenant = "";
  EXPECT_THAT(ids(*store->list(query)), ElementsAre(single));
  query.tenant = "nobody";
  EXPECT_TRUE(store->list(query)->jobs.empty());
}

TEST_P(JobStoreTest, AdmissionLimitsEachTenantsActiveJobsAndStoredBytes) {
  auto store = open_store();
  NewJob job = tenant_job("acme", "scene-1");
  job.admission.max_active_jobs = 2;
  ASSERT_TRUE(store->create(job).ok());
  ASSERT_TRUE(store->create(job).ok());
  absl::Status refused = store->create(job).status();
  EXPECT_EQ(refused.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(refused.message(), HasSubstr("tenant-max-active-jobs = 2"));
  NewJob other = job;
  other.tenant = "globex";
  EXPECT_TRUE(store->create(other).ok());
  // A finished job no longer counts as active.
  ASSERT_TRUE(testing::claim(*store, kT0).ok());
  JobOutcome outcome;
  outcome.result = std::string(1000, 'r');
  outcome.end_time = kT0;
  absl::StatusOr<std::optional<ClaimedJob>> claimed = testing::claim(*store, kT0);
  ASSERT_TRUE(claimed.ok() && claimed->has_value());
  ListQuery query;
  query.tenant = "acme";
  const std::vector<std::string> acme = ids(*store->list(query));
  ASSERT_EQ(acme.size(), 2u);
  ASSERT_TRUE(testing::finish_run(*store, acme[0], outcome).ok());
  EXPECT_TRUE(store->create(job).ok());

  // Stored bytes: each job's scene and targets ("scene-1", "targets of scene-1": 25 bytes),
  // plus the finished one's 1000-byte result.
  NewJob sized = tenant_job("acme", "scene-1");
  sized.admission.max_stored_bytes = 3 * 25 + 1000 + 25;  // exactly one more fits
  ASSERT_TRUE(store->create(sized).ok()) << "stored so far: 3 jobs and a result";
  refused = store->create(sized).status();
  EXPECT_EQ(refused.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(refused.message(), HasSubstr("tenant-max-stored-bytes = 1100"));
  sized.tenant = "initech";
  EXPECT_TRUE(store->create(sized).ok());
}

}  // namespace
}  // namespace luxbound::service
