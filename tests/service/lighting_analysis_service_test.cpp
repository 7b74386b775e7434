// The gRPC service in-process: a LuxboundServer on 127.0.0.1:0 in the test process, talked
// to through the generated stub.
#include "server/service/lighting_analysis_service.h"

#include <gmock/gmock.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "server/api/scene_json.h"
#include "server/service/grpc_status.h"
#include "server/service/job_id.h"
#include "server/service/logging.h"
#include "server/service/luxbound_server.h"
#include "server/service/sqlite_job_store.h"
#include "service/grpc_test_client.h"
#include "service/temp_dir.h"
#include "service/test_scenes.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using testing::bad_request_of;
using ::testing::Contains;
using testing::get_job;
using ::testing::HasSubstr;
using testing::in_seconds;
using ::testing::Property;
using testing::submit;
using testing::wait_for_state;
using testing::watch;

class LightingAnalysisServiceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { configure_logging("warn", LogFormat::kText).IgnoreError(); }

  void SetUp() override { start(); }

  void start(double grace_seconds = 0) {
    ServerOptions options;
    options.listen = "127.0.0.1:0";
    options.data_dir = (dir_.path() / "data").string();
    options.shutdown_grace = absl::Seconds(grace_seconds);
    absl::StatusOr<std::unique_ptr<LuxboundServer>> server = LuxboundServer::start(options);
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    channel_ = testing::make_channel(server_->address());
    stub_ = luxbound::v1::LightingAnalysis::NewStub(channel_);
  }

  void restart(double grace_seconds = 0) {
    server_.reset();
    start(grace_seconds);
  }

  Job submit_ok(const luxbound::v1::Scene& scene, const luxbound::v1::Targets& targets,
                const std::string& request_id = "") {
    Job job;
    const grpc::Status status = submit(*stub_, scene, targets, &job, request_id);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return job;
  }

  grpc::Status cancel(const std::string& name, Job* job) {
    grpc::ClientContext context;
    luxbound::v1::CancelJobRequest request;
    request.set_name(name);
    return stub_->CancelJob(&context, request, job);
  }

  grpc::Status get_result(const std::string& name, luxbound::v1::SolveResult* result) {
    grpc::ClientContext context;
    luxbound::v1::GetResultRequest request;
    request.set_name(name);
    return stub_->GetResult(&context, request, result);
  }

  grpc::Status remove(const std::string& name) {
    grpc::ClientContext context;
    luxbound::v1::DeleteJobRequest request;
    request.set_name(name);
    google::protobuf::Empty empty;
    return stub_->DeleteJob(&context, request, &empty);
  }

  grpc::Status list(const luxbound::v1::ListJobsRequest& request,
                    luxbound::v1::ListJobsResponse* response) {
    grpc::ClientContext context;
    return stub_->ListJobs(&context, request, response);
  }

  testing::TempDir dir_;
  std::unique_ptr<LuxboundServer> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<testing::Stub> stub_;
};

TEST_F(LightingAnalysisServiceTest, SubmitWatchAndResultMatchTheLocalSolve) {
  const luxbound::v1::Scene scene = api::demo_office_scene();
  const luxbound::v1::Targets targets = testing::demo_targets(2000);
  const Job submitted = submit_ok(scene, targets);
  EXPECT_THAT(submitted.name(), ::testing::StartsWith("jobs/"));
  EXPECT_EQ(submitted.state(), Job::QUEUED);
  EXPECT_EQ(submitted.scene_name(), "demo-office");
  EXPECT_EQ(submitted.targets().budget().max_elements(), 2000);
  EXPECT_TRUE(submitted.has_create_time());

  const testing::Watched watched = watch(*stub_, submitted.name());
  ASSERT_TRUE(watched.status.ok()) << watched.status.error_message();
  ASSERT_GE(watched.events.size(), 2u);
  const Job& last = watched.events.back();
  EXPECT_EQ(last.state(), Job::SUCCEEDED);
  EXPECT_TRUE(last.has_end_time());
  int progress_events = 0;
  for (size_t i = 0; i + 1 < watched.events.size(); ++i) {
    const Job& e = watched.events[i];
    EXPECT_FALSE(is_terminal(e.state()));
    if (e.state() == Job::RUNNING && e.progress().elements() > 0) {
      ++progress_events;
      EXPECT_GE(e.progress().fraction_met(), 0);
      EXPECT_LE(e.progress().fraction_met(), 1);
      EXPECT_GT(e.progress().widest_range_lux(), 0);
      EXPECT_GE(e.progress().elapsed_seconds(), 0);
      EXPECT_TRUE(e.progress().has_eta_seconds());
    }
  }
  EXPECT_GE(progress_events, 1) << "no progress event before the terminal one";

  luxbound::v1::SolveResult result;
  const grpc::Status status = get_result(submitted.name(), &result);
  ASSERT_TRUE(status.ok()) << status.error_message();
  testing::clear_run_dependent_stats(&result);
  const luxbound::v1::SolveResult local = testing::local_result(scene, targets);
  std::string differences;
  google::protobuf::util::MessageDifferencer differ;
  differ.ReportDifferencesToString(&differences);
  const bool same = differ.Compare(local, result);
  EXPECT_TRUE(same) << differences;
  // The same document that `luxbound solve --out` writes.
  EXPECT_EQ(api::result_to_json(result), api::result_to_json(local));
}

TEST_F(LightingAnalysisServiceTest, AnInvalidSceneGetsOneFieldViolationPerProblem) {
  luxbound::v1::Scene scene = testing::tiny_scene();
  scene.mutable_surfaces(0)->set_reflectance(1.2);
  scene.mutable_grids(0)->set_count_u(0);
  luxbound::v1::Targets targets = testing::loose_targets();
  targets.mutable_outputs()->add_points("no-such-point");
  Job job;
  const grpc::Status status = submit(*stub_, scene, targets, &job);
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(status.error_message(), HasSubstr("scene.surfaces[0].reflectance"));
  const google::rpc::BadRequest bad = bad_request_of(status);
  using Violation = google::rpc::BadRequest::FieldViolation;
  EXPECT_THAT(bad.field_violations(),
              Contains(Property(&Violation::field, "scene.surfaces[0].reflectance")));
  EXPECT_THAT(bad.field_violations(),
              Contains(Property(&Violation::field, "scene.grids[0].count_u")));
  EXPECT_THAT(bad.field_violations(),
              Contains(Property(&Violation::field, "targets.outputs.points[0]")));
  for (const Violation& v : bad.field_violations()) EXPECT_FALSE(v.description().empty());

  luxbound::v1::ListJobsResponse listed;
  ASSERT_TRUE(list({}, &listed).ok());
  EXPECT_EQ(listed.jobs_size(), 0) << "an invalid submission must not be stored";
}

// 1500 problems once made the BadRequest details exceed gRPC's 8 KiB metadata limit, and the
// client got RESOURCE_EXHAUSTED instead of any of them. Now the first are listed and the last
// entry counts the rest, within a few KiB.
TEST_F(LightingAnalysisServiceTest, ManyProblemsAreListedUpToACapAndCounted) {
  luxbound::v1::Scene scene = testing::tiny_scene();
  constexpr int kProblems = 1500;
  for (int i = 0; i < kProblems; ++i) {
    luxbound::v1::Surface* s = scene.add_surfaces();
    *s = scene.surfaces(0);
    s->set_id(absl::StrCat("bad", i));
    s->set_reflectance(1.5);
  }
  Job job;
  const grpc::Status status = submit(*stub_, scene, testing::loose_targets(), &job);
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
  EXPECT_THAT(
      status.error_message(),
      HasSubstr("scene.surfaces[2].reflectance: 1.5 is outside [0, 1) (and 1499 more problems"));
  const google::rpc::BadRequest bad = bad_request_of(status);
  ASSERT_GE(bad.field_violations_size(), 11);
  ASSERT_LE(bad.field_violations_size(), static_cast<int>(kMaxListedViolations) + 1);
  const int listed = bad.field_violations_size() - 1;
  for (int i = 0; i < listed; ++i) {
    EXPECT_EQ(bad.field_violations(i).field(),
              absl::StrCat("scene.surfaces[", i + 2, "].reflectance"));
  }
  EXPECT_EQ(bad.field_violations(listed).field(), "");
  EXPECT_EQ(bad.field_violations(listed).description(),
            absl::StrCat("and ", kProblems - listed, " more problems not listed"));
  // Measured: the trailer carries the details base64-encoded (4/3 of the bytes).
  const size_t encoded = (status.error_details().size() + 2) / 3 * 4;
  EXPECT_LT(encoded + status.error_message().size(), 4096u)
      << status.error_details().size() << " bytes of details";
  std::printf("%d violations listed: details %zu bytes, %zu base64-encoded\n", listed,
              status.error_details().size(), encoded);
}

// Bytes that do not decode as the request message are the client's fault. gRPC's sync server
// answers them INTERNAL with an empty message before any handler runs; the interceptor of
// server/service/undecodable_request.h turns that into INVALID_ARGUMENT.
TEST_F(LightingAnalysisServiceTest, UndecodableRequestsAreInvalidArgument) {
  luxbound::v1::SubmitJobRequest request;
  *request.mutable_scene() = testing::tiny_scene();
  request.mutable_scene()->set_name("NAME");
  *request.mutable_targets() = testing::loose_targets();
  const std::string valid = request.SerializeAsString();
  std::string bad_utf8 = valid;
  bad_utf8.replace(bad_utf8.find("NAME"), 4, "\xff\xfe\xc0\x80");
  const std::string submit = "/luxbound.v1.LightingAnalysis/SubmitJob";
  luxbound::v1::GetJobRequest get;
  get.set_name("jobs/QQQQ");
  std::string get_bad_utf8 = get.SerializeAsString();
  get_bad_utf8.replace(get_bad_utf8.find("QQQQ"), 4, "\xed\xa0\x80\xff");
  const struct {
    std::string method, bytes, what;
  } cases[] = {
      {submit, bad_utf8, "invalid UTF-8 in scene.name"},
      {submit, valid.substr(0, valid.size() / 2), "truncated"},
      {submit, std::string("\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\x01", 11), "random bytes"},
      {"/luxbound.v1.LightingAnalysis/GetJob", get_bad_utf8, "invalid UTF-8 in name"},
      {"/luxbound.v1.LightingAnalysis/WatchJob", "\x0a\x05jobs", "truncated, streaming"},
  };
  for (const auto& c : cases) {
    std::string response;
    const grpc::Status status = testing::raw_unary(channel_, c.method, c.bytes, &response);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.what;
    EXPECT_THAT(status.error_message(),
                HasSubstr(absl::StrCat("the request is not a valid ", c.method, " request")))
        << c.what;
  }
  // The same bytes, valid, still work, and a handler's own errors pass unchanged.
  std::string response;
  EXPECT_TRUE(testing::raw_unary(channel_, submit, valid, &response).ok());
  get.set_name("jobs/0123456789abcdef");
  EXPECT_EQ(testing::raw_unary(channel_, "/luxbound.v1.LightingAnalysis/GetJob",
                               get.SerializeAsString(), &response)
                .error_code(),
            grpc::StatusCode::NOT_FOUND);
  luxbound::v1::ListJobsResponse listed;
  ASSERT_TRUE(list({}, &listed).ok());
  EXPECT_EQ(listed.jobs_size(), 1) << "only the valid submission is stored";
}

TEST_F(LightingAnalysisServiceTest, ASubmissionWithoutASceneIsInvalid) {
  grpc::ClientContext context;
  luxbound::v1::SubmitJobRequest request;
  request.set_request_id("has space");
  Job job;
  const grpc::Status status = stub_->SubmitJob(&context, request, &job);
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  const google::rpc::BadRequest bad = bad_request_of(status);
  ASSERT_EQ(bad.field_violations_size(), 2);
  EXPECT_EQ(bad.field_violations(0).field(), "request_id");
  EXPECT_EQ(bad.field_violations(1).field(), "scene");
}

TEST_F(LightingAnalysisServiceTest, UnknownAndMalformedJobNames) {
  luxbound::v1::SolveResult result;
  grpc::Status status = get_result("jobs/0123456789abcdef", &result);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_THAT(status.error_message(), HasSubstr("jobs/0123456789abcdef"));
  grpc::ClientContext context;
  luxbound::v1::GetJobRequest request;
  request.set_name("jobs/../etc");
  Job job;
  status = stub_->GetJob(&context, request, &job);
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  const google::rpc::BadRequest bad = bad_request_of(status);
  ASSERT_EQ(bad.field_violations_size(), 1);
  EXPECT_EQ(bad.field_violations(0).field(), "name");
  EXPECT_EQ(remove("jobs/0123456789abcdef").error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(cancel("jobs/0123456789abcdef", &job).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(LightingAnalysisServiceTest, ResubmittingWithTheSameRequestIdReturnsTheSameJob) {
  const Job first = submit_ok(testing::tiny_scene(), testing::loose_targets(), "retry-me-1");
  const Job second = submit_ok(testing::tiny_scene(), testing::loose_targets(), "retry-me-1");
  EXPECT_EQ(second.name(), first.name());
  EXPECT_EQ(second.request_id(), "retry-me-1");
  luxbound::v1::Scene other = testing::tiny_scene();
  other.set_name("other");
  Job job;
  EXPECT_EQ(submit(*stub_, other, testing::loose_targets(), &job, "retry-me-1").error_code(),
            grpc::StatusCode::ALREADY_EXISTS);
  const Job third = submit_ok(testing::tiny_scene(), testing::loose_targets(), "retry-me-2");
  EXPECT_NE(third.name(), first.name());
  // Also after a restart: the request_id is stored with the job.
  wait_for_state(*stub_, first.name(), Job::SUCCEEDED);
  restart();
  EXPECT_EQ(submit_ok(testing::tiny_scene(), testing::loose_targets(), "retry-me-1").name(),
            first.name());
}

TEST_F(LightingAnalysisServiceTest, GetResultOfAnUnfinishedJobIsAFailedPrecondition) {
  const Job slow = submit_ok(api::demo_office_scene(), testing::slow_targets(30));
  const Job queued = submit_ok(testing::tiny_scene(), testing::loose_targets());
  luxbound::v1::SolveResult result;
  EXPECT_EQ(get_result(queued.name(), &result).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(get_result(slow.name(), &result).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(remove(slow.name()).error_code(), grpc::StatusCode::FAILED_PRECONDITION);

  // The queued job is cancelled at once; the running one at its next round.
  Job job;
  ASSERT_TRUE(cancel(queued.name(), &job).ok());
  EXPECT_EQ(job.state(), Job::CANCELLED);
  EXPECT_EQ(wait_for_state(*stub_, slow.name(), Job::RUNNING).state(), Job::RUNNING);
  ASSERT_TRUE(cancel(slow.name(), &job).ok());
  EXPECT_TRUE(job.state() == Job::CANCELLED || job.cancel_requested());
  const testing::Watched watched = watch(*stub_, slow.name());
  ASSERT_TRUE(watched.status.ok()) << watched.status.error_message();
  EXPECT_EQ(watched.events.back().state(), Job::CANCELLED);
  EXPECT_EQ(get_result(slow.name(), &result).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  Job again;
  ASSERT_TRUE(cancel(slow.name(), &again).ok());  // cancelling a CANCELLED job is harmless
  EXPECT_EQ(again.state(), Job::CANCELLED);
}

TEST_F(LightingAnalysisServiceTest, DeleteRemovesAFinishedJob) {
  const Job job = submit_ok(testing::tiny_scene(), testing::loose_targets());
  ASSERT_EQ(wait_for_state(*stub_, job.name(), Job::SUCCEEDED).state(), Job::SUCCEEDED);
  Job cancelled;
  EXPECT_EQ(cancel(job.name(), &cancelled).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  ASSERT_TRUE(remove(job.name()).ok());
  grpc::ClientContext context;
  luxbound::v1::GetJobRequest request;
  request.set_name(job.name());
  Job gone;
  EXPECT_EQ(stub_->GetJob(&context, request, &gone).error_code(), grpc::StatusCode::NOT_FOUND);
  luxbound::v1::SolveResult result;
  EXPECT_EQ(get_result(job.name(), &result).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(LightingAnalysisServiceTest, ListJobsPagesAndFilters) {
  std::vector<std::string> names;
  for (int i = 0; i < 5; ++i) {
    names.push_back(submit_ok(testing::tiny_scene(), testing::loose_targets()).name());
  }
  for (const std::string& name : names) wait_for_state(*stub_, name, Job::SUCCEEDED);
  const Job cancelled = submit_ok(api::demo_office_scene(), testing::slow_targets(30));
  Job job;
  ASSERT_TRUE(cancel(cancelled.name(), &job).ok());
  ASSERT_EQ(wait_for_state(*stub_, cancelled.name(), Job::CANCELLED).state(), Job::CANCELLED);

  luxbound::v1::ListJobsRequest request;
  request.set_page_size(2);
  request.add_states(Job::SUCCEEDED);
  std::vector<std::string> listed;
  int pages = 0;
  for (;;) {
    luxbound::v1::ListJobsResponse response;
    const grpc::Status status = list(request, &response);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ++pages;
    for (const Job& listed_job : response.jobs()) listed.push_back(listed_job.name());
    if (response.next_page_token().empty()) break;
    request.set_page_token(response.next_page_token());
  }
  EXPECT_EQ(pages, 3);
  EXPECT_EQ(listed, names);

  // A token only fits the filter it was made for.
  luxbound::v1::ListJobsRequest other;
  other.set_page_token(request.page_token());
  luxbound::v1::ListJobsResponse response;
  grpc::Status status = list(other, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(bad_request_of(status).field_violations(0).field(), "page_token");
  other.set_page_token("not-a-token");
  EXPECT_EQ(list(other, &response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  other.clear_page_token();
  other.set_page_size(-1);
  EXPECT_EQ(list(other, &response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);

  other.set_page_size(0);  // the default page holds all six
  ASSERT_TRUE(list(other, &response).ok());
  EXPECT_EQ(response.jobs_size(), 6);
  EXPECT_TRUE(response.next_page_token().empty());
}

TEST_F(LightingAnalysisServiceTest, ShutdownEndsWatchesAndRequeuesTheRunningJob) {
  const Job slow = submit_ok(api::demo_office_scene(), testing::slow_targets(30));
  ASSERT_EQ(wait_for_state(*stub_, slow.name(), Job::RUNNING).state(), Job::RUNNING);
  std::future<testing::Watched> watched =
      std::async(std::launch::async, [&] { return watch(*stub_, slow.name(), 120); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the watch is connected
  const absl::Time before = absl::Now();
  server_->shutdown();
  ASSERT_EQ(watched.wait_for(std::chrono::seconds(30)), std::future_status::ready)
      << "WatchJob hangs after shutdown";
  EXPECT_LT(absl::Now() - before, absl::Seconds(20));
  const testing::Watched result = watched.get();
  EXPECT_EQ(result.status.error_code(), grpc::StatusCode::UNAVAILABLE)
      << result.status.error_message();

  server_.reset();
  absl::StatusOr<std::unique_ptr<SqliteJobStore>> store =
      SqliteJobStore::open(dir_.path() / "data");
  ASSERT_TRUE(store.ok()) << store.status();
  absl::StatusOr<std::string> id = job_id_from_name(slow.name());
  ASSERT_TRUE(id.ok());
  absl::StatusOr<JobRecord> record = (*store)->get(*id);
  ASSERT_TRUE(record.ok());
  EXPECT_EQ(record->state, Job::QUEUED);
  EXPECT_EQ(record->crash_requeues, 0);  // a graceful stop is not a crash
}

TEST_F(LightingAnalysisServiceTest, DrainingIsNotServingAndTakesNoNewJobs) {
  restart(/*grace_seconds=*/30);
  EXPECT_EQ(testing::health_status(channel_), 1);
  EXPECT_EQ(testing::health_status(channel_, "luxbound.v1.LightingAnalysis"), 1);
  const Job slow = submit_ok(api::demo_office_scene(), testing::slow_targets(2));
  ASSERT_EQ(wait_for_state(*stub_, slow.name(), Job::RUNNING).state(), Job::RUNNING);
  std::thread stopper([&] { server_->shutdown(); });  // waits for the running job
  int health = 1;
  for (int i = 0; i < 200 && health == 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    health = testing::health_status(channel_);
  }
  EXPECT_EQ(health, 2);  // NOT_SERVING
  Job job;
  const grpc::Status status =
      submit(*stub_, testing::tiny_scene(), testing::loose_targets(), &job, "during-drain");
  const Job during = get_job(*stub_, slow.name());
  stopper.join();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_NE(during.state(), Job::STATE_UNSPECIFIED) << "GetJob must still answer while draining";
  // The running job had the grace period to finish, and did.
  restart();
  EXPECT_EQ(get_job(*stub_, slow.name()).state(), Job::SUCCEEDED);
}

TEST_F(LightingAnalysisServiceTest, RequestsLargerThanGrpcsDefault4MiBAreAccepted) {
  luxbound::v1::Scene scene = testing::tiny_scene();
  scene.set_name(std::string(8 << 20, 'x'));  // free text of any length: 8 MiB
  const Job job = submit_ok(scene, testing::loose_targets());
  EXPECT_EQ(job.scene_name().size(), 1024u + 3);  // cut, with "..."
  EXPECT_EQ(wait_for_state(*stub_, job.name(), Job::SUCCEEDED).state(), Job::SUCCEEDED);
}

TEST_F(LightingAnalysisServiceTest, ErrorsQuoteOnlyABoundedPrefixOfTheInput) {
  luxbound::v1::Targets targets = testing::loose_targets();
  targets.mutable_outputs()->add_points(std::string(100000, 'q'));  // no such point
  Job job;
  const grpc::Status status = testing::submit(*stub_, testing::tiny_scene(), targets, &job);
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_LT(status.error_message().size(), 1200u);
  const google::rpc::BadRequest bad = testing::bad_request_of(status);
  ASSERT_EQ(bad.field_violations_size(), 1);
  EXPECT_EQ(bad.field_violations(0).field(), "targets.outputs.points[0]");
  EXPECT_LE(bad.field_violations(0).description().size(), 1024u + 3);
  EXPECT_THAT(bad.field_violations(0).description(), HasSubstr("qqqq"));

  luxbound::v1::GetJobRequest request;
  request.set_name(std::string(100000, 'n'));
  grpc::ClientContext context;
  const grpc::Status get = stub_->GetJob(&context, request, &job);
  EXPECT_EQ(get.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_LT(get.error_message().size(), 200u);
}

TEST_F(LightingAnalysisServiceTest, ReflectionIsOffUnlessAskedFor) {
  std::string response;
  EXPECT_EQ(testing::list_services_by_reflection(channel_, &response).error_code(),
            grpc::StatusCode::UNIMPLEMENTED);

  ServerOptions options;
  options.listen = "127.0.0.1:0";
  options.data_dir = (dir_.path() / "other").string();
  options.reflection = true;
  absl::StatusOr<std::unique_ptr<LuxboundServer>> other = LuxboundServer::start(options);
  ASSERT_TRUE(other.ok()) << other.status();
  const grpc::Status status =
      testing::list_services_by_reflection(testing::make_channel((*other)->address()), &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_THAT(response, HasSubstr("luxbound.v1.LightingAnalysis"));
}

TEST_F(LightingAnalysisServiceTest, AWatchEndsWhenItsClientCancels) {
  const Job slow = submit_ok(api::demo_office_scene(), testing::slow_targets(30));
  grpc::ClientContext context;
  luxbound::v1::WatchJobRequest request;
  request.set_name(slow.name());
  auto reader = stub_->WatchJob(&context, request);
  luxbound::v1::WatchJobResponse response;
  ASSERT_TRUE(reader->Read(&response));
  context.TryCancel();
  while (reader->Read(&response)) {
  }
  EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::CANCELLED);
  Job job;
  ASSERT_TRUE(cancel(slow.name(), &job).ok());
  // Teardown then shuts the server down: it must not wait for the gone watcher.
}

}  // namespace
}  // namespace luxbound::service
