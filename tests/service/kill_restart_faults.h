// The kill -9 fault run behind the "fault figures" of server/service/README.md: clients keep
// submitting jobs (each with its own request_id, retried with the same one until a submission
// is acknowledged) while the real luxbound-server is killed with SIGKILL at random moments
// (aimed at a submission in flight, at an outcome about to be committed, or anywhere) and
// restarted on the same data directory and port. Afterwards every acknowledged request must
// have exactly one job, SUCCEEDED, with a result equal to the undisturbed in-process solve;
// then a SIGTERM with a job running must drain within the grace. Used by
// kill_restart_faults_test (a few kills, in ctest) and luxbound-fault-run (as many as asked).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "server/api/demo_scene.h"
#include "service/grpc_test_client.h"
#include "service/server_process.h"
#include "service/test_scenes.h"

namespace luxbound::service::testing {

struct FaultRunOptions {
  std::string server_binary;
  std::string dir;  // holds data/ and server.log
  int kills = 20;
  int clients = 4;
  uint32_t seed = 1;
  double min_gap_s = 0.15;  // between a (re)start and the next kill, uniform in [min, max]
  double max_gap_s = 0.9;
  double shutdown_grace_s = 2;
  double submit_pause_s = 0.2;  // each client between its acknowledged submissions
};

struct FaultRunReport {
  int kills = 0;
  int kills_with_submissions_in_flight = 0;
  int requeued_after_kill = 0;  // "its run's lease expired ...: re-queued" lines
  int kills_mid_solve = 0, jobs_killed_mid_solve = 0;                // fault_run::kill_moments
  int kills_in_outcome_write = 0, jobs_killed_in_outcome_write = 0;  // solved, not yet stored
  int submit_attempts_failed = 0;  // RPC errors while the server was down or dying
  int acknowledged = 0;
  int jobs_listed = 0;
  int lost = 0;        // acknowledged, but no SUCCEEDED job with its request_id
  int duplicated = 0;  // request_ids with more than one job, or another job than acknowledged
  int wrong_result = 0;
  int most_attempts = 0;
  double sigterm_exit_s = -1;  // SIGTERM to exit, with a job running
  int sigterm_exit_code = -1;
  std::vector<std::string> problems;  // one line each
};

namespace fault_run {

struct Variant {
  luxbound::v1::Scene scene;
  luxbound::v1::Targets targets;
  std::string expected;  // the undisturbed result, run-dependent stats cleared
};

// Deterministic jobs (no time budget decides): a few-millisecond one, and the demo office to
// an element budget (several refinement rounds, a fraction of a second) so that kills land
// mid-solve too.
inline std::vector<Variant> variants() {
  std::vector<Variant> v = {{tiny_scene(), loose_targets(), ""},
                            {api::demo_office_scene(), demo_targets(600), ""}};
  for (Variant& variant : v) {
    variant.expected = local_result(variant.scene, variant.targets).SerializeAsString();
  }
  return v;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Reconnects within a fraction of a second of a restart (gRPC's default backoff grows to
// minutes over repeated failures).
inline std::shared_ptr<grpc::Channel> fast_reconnect_channel(const std::string& address) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(256 << 20);
  args.SetMaxSendMessageSize(256 << 20);
  args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, 50);
  args.SetInt(GRPC_ARG_MIN_RECONNECT_BACKOFF_MS, 50);
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 300);
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
}

// Returns once a line containing `what` is appended to the file (or at `end`).
inline void wait_for_new_line(const std::string& path, const std::string& what,
                              std::chrono::steady_clock::time_point end) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  std::string tail;
  char buffer[4096];
  while (std::chrono::steady_clock::now() < end) {
    in.clear();
    in.read(buffer, sizeof buffer);
    const std::streamsize n = in.gcount();
    if (n == 0) {
      std::this_thread::yield();
      continue;
    }
    tail.append(buffer, static_cast<size_t>(n));
    if (tail.find(what) != std::string::npos) return;
    if (tail.size() > what.size()) tail.erase(0, tail.size() - what.size());
  }
}

inline int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Where the kills fell, from the server log (appended to by every server of the run): a job
// that a server logged as running, or as solved ("succeeded in": logged before its outcome's
// commit), and that the next server found RUNNING and re-queued was killed mid-solve, or
// between the end of its solve and the commit of its outcome (the result write).
struct KillMoments {
  int kills_mid_solve = 0, jobs_mid_solve = 0;
  int kills_in_outcome_write = 0, jobs_in_outcome_write = 0;
};

inline std::string job_of(const std::string& line) {
  const size_t at = line.find(" jobs/");
  if (at == std::string::npos) return "";
  const size_t end = line.find(':', at);
  return end == std::string::npos ? "" : line.substr(at + 1, end - at - 1);
}

inline KillMoments kill_moments(const std::string& log) {
  constexpr const char* kRequeued =
      "its run's lease expired (the server running it stopped): re-queued";
  // A server's recovery lines come before its "serving on": so each stretch from one
  // "serving on" to the next holds a server's lines, then its successor's recovery.
  std::vector<std::vector<std::string>> stretches(1);
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.find("luxbound-server: serving on ") != std::string::npos) stretches.emplace_back();
    stretches.back().push_back(line);
  }
  KillMoments moments;
  for (const std::vector<std::string>& stretch : stretches) {
    std::map<std::string, std::string> last;  // job -> its last line before the kill
    int solving = 0, writing = 0;
    for (const std::string& line : stretch) {
      const std::string job = job_of(line);
      if (job.empty()) continue;
      if (line.find(kRequeued) == std::string::npos) {
        last[job] = line;
        continue;
      }
      const auto found = last.find(job);
      if (found == last.end()) continue;
      if (found->second.find(": succeeded in ") != std::string::npos) {
        ++writing;
      } else if (found->second.find(": running: attempt") != std::string::npos) {
        ++solving;
      }
    }
    moments.kills_mid_solve += solving > 0;
    moments.jobs_mid_solve += solving;
    moments.kills_in_outcome_write += writing > 0;
    moments.jobs_in_outcome_write += writing;
  }
  return moments;
}

}  // namespace fault_run

inline FaultRunReport run_kill_restart_faults(const FaultRunOptions& options) {
  using fault_run::Variant;
  FaultRunReport report;
  const std::vector<Variant> variants = fault_run::variants();
  const std::string data_dir = options.dir + "/data";
  const std::string log_path = options.dir + "/server.log";
  std::mt19937 random(options.seed);

  std::vector<std::string> args = {"--listen",
                                   "127.0.0.1:0",
                                   "--data-dir",
                                   data_dir,
                                   "--workers",
                                   "2",
                                   "--threads-per-job",
                                   "1",
                                   "--shutdown-grace-seconds",
                                   std::to_string(options.shutdown_grace_s)};
  std::unique_ptr<ServerProcess> server =
      ServerProcess::start(options.server_binary, args, log_path);
  if (server == nullptr) {
    report.problems.push_back("the server did not start");
    return report;
  }
  const std::string address = server->address();
  args[1] = address;  // restarts keep the port, so that the clients' channels reconnect

  // Clients: submit request "c<i>-<n>" until acknowledged, then the next.
  std::mutex mu;
  std::map<std::string, std::pair<std::string, int>> acknowledged;  // request -> job, variant
  std::atomic<bool> stop{false};
  std::atomic<int> in_flight{0}, failed_attempts{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < options.clients; ++c) {
    clients.emplace_back([&, c] {
      auto channel = fault_run::fast_reconnect_channel(address);
      auto stub = luxbound::v1::LightingAnalysis::NewStub(channel);
      for (int n = 0; !stop; ++n) {
        const std::string request_id = "c" + std::to_string(c) + "-" + std::to_string(n);
        const int variant = (c + n) % static_cast<int>(variants.size());
        while (!stop) {
          luxbound::v1::Job job;
          ++in_flight;
          grpc::ClientContext context;
          context.set_deadline(in_seconds(10));
          context.set_wait_for_ready(true);  // through the restarts
          luxbound::v1::SubmitJobRequest request;
          *request.mutable_scene() = variants[variant].scene;
          *request.mutable_targets() = variants[variant].targets;
          request.set_request_id(request_id);
          const grpc::Status status = stub->SubmitJob(&context, request, &job);
          --in_flight;
          if (status.ok()) {
            std::lock_guard lock(mu);
            acknowledged[request_id] = {job.name(), variant};
            break;
          }
          ++failed_attempts;
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(options.submit_pause_s));
      }
    });
  }

  for (int k = 0; k < options.kills; ++k) {
    std::uniform_real_distribution<double> gap(options.min_gap_s, options.max_gap_s);
    std::this_thread::sleep_for(std::chrono::duration<double>(gap(random)));
    // A third of the kills aim at a submission in flight, a third at an outcome's commit
    // (just after a "succeeded in" line, which the runner logs before it stores the
    // outcome), each for up to 1 s; the rest fall where the pause ends.
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    if (k % 3 == 0) {
      while (in_flight == 0 && std::chrono::steady_clock::now() < end) std::this_thread::yield();
    } else if (k % 3 == 1) {
      fault_run::wait_for_new_line(log_path, ": succeeded in ", end);
    }
    if (in_flight > 0) ++report.kills_with_submissions_in_flight;
    server->signal(SIGKILL);
    server->wait();
    ++report.kills;
    server = ServerProcess::start(options.server_binary, args, log_path);
    if (server == nullptr) {
      report.problems.push_back("the server did not restart after kill " + std::to_string(k + 1));
      stop = true;
      for (std::thread& t : clients) t.join();
      return report;
    }
  }
  stop = true;
  for (std::thread& t : clients) t.join();
  report.submit_attempts_failed = failed_attempts;

  // Every acknowledged job to its end, then the whole list.
  auto stub = make_stub(address);
  report.acknowledged = static_cast<int>(acknowledged.size());
  for (const auto& [request_id, job] : acknowledged) watch(*stub, job.first, 300);
  std::map<std::string, std::vector<luxbound::v1::Job>> by_request;
  std::string token;
  do {
    grpc::ClientContext context;
    luxbound::v1::ListJobsRequest request;
    request.set_page_size(1000);
    request.set_page_token(token);
    luxbound::v1::ListJobsResponse response;
    if (!stub->ListJobs(&context, request, &response).ok()) {
      report.problems.push_back("ListJobs failed");
      break;
    }
    for (const luxbound::v1::Job& job : response.jobs()) {
      by_request[job.request_id()].push_back(job);
      ++report.jobs_listed;
      report.most_attempts = std::max(report.most_attempts, job.attempts());
    }
    token = response.next_page_token();
  } while (!token.empty());
  for (const auto& [request_id, jobs] : by_request) {
    if (jobs.size() > 1) {
      ++report.duplicated;
      report.problems.push_back(request_id + ": " + std::to_string(jobs.size()) + " jobs");
    }
  }
  for (const auto& [request_id, job] : acknowledged) {
    const auto found = by_request.find(request_id);
    if (found == by_request.end() ||
        found->second.front().state() != luxbound::v1::Job::SUCCEEDED) {
      ++report.lost;
      report.problems.push_back(request_id + ": " + job.first + " " +
                                (found == by_request.end() ? std::string("missing")
                                                           : luxbound::v1::Job::State_Name(
                                                                 found->second.front().state())));
      continue;
    }
    if (found->second.front().name() != job.first) {
      ++report.duplicated;
      report.problems.push_back(request_id + ": acknowledged as " + job.first + ", stored as " +
                                found->second.front().name());
      continue;
    }
    grpc::ClientContext context;
    luxbound::v1::GetResultRequest request;
    request.set_name(job.first);
    luxbound::v1::SolveResult result;
    if (!stub->GetResult(&context, request, &result).ok()) {
      ++report.wrong_result;
      report.problems.push_back(job.first + ": no result");
      continue;
    }
    clear_run_dependent_stats(&result);
    if (result.SerializeAsString() != variants[job.second].expected) {
      ++report.wrong_result;
      report.problems.push_back(job.first + ": result differs from the undisturbed solve");
    }
  }

  // SIGTERM with a job running: the drain stops it after the grace (plus one round).
  luxbound::v1::Job slow;
  if (submit(*stub, api::demo_office_scene(), slow_targets(120), &slow).ok() &&
      wait_for_state(*stub, slow.name(), luxbound::v1::Job::RUNNING).state() ==
          luxbound::v1::Job::RUNNING) {
    const auto t0 = std::chrono::steady_clock::now();
    server->signal(SIGTERM);
    report.sigterm_exit_code = server->wait(60);
    report.sigterm_exit_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } else {
    report.problems.push_back("the SIGTERM job did not start");
  }
  const std::string log = fault_run::read_text(log_path);
  report.requeued_after_kill = fault_run::count_of(
      log, "its run's lease expired (the server running it stopped): re-queued");
  const fault_run::KillMoments moments = fault_run::kill_moments(log);
  report.kills_mid_solve = moments.kills_mid_solve;
  report.jobs_killed_mid_solve = moments.jobs_mid_solve;
  report.kills_in_outcome_write = moments.kills_in_outcome_write;
  report.jobs_killed_in_outcome_write = moments.jobs_in_outcome_write;
  return report;
}

inline void print_fault_report(const FaultRunOptions& options, const FaultRunReport& r) {
  std::printf("| kill -9 | %d (seed %u, %.2f-%.2f s apart, %d clients) |\n", r.kills, options.seed,
              options.min_gap_s, options.max_gap_s, options.clients);
  std::printf("| kills with submissions in flight | %d |\n", r.kills_with_submissions_in_flight);
  std::printf("| running jobs re-queued by the restarts | %d |\n", r.requeued_after_kill);
  std::printf("| kills mid-solve (jobs) | %d (%d) |\n", r.kills_mid_solve, r.jobs_killed_mid_solve);
  std::printf("| kills between a solve's end and its outcome's commit (jobs) | %d (%d) |\n",
              r.kills_in_outcome_write, r.jobs_killed_in_outcome_write);
  std::printf("| submission attempts that failed (retried, same request_id) | %d |\n",
              r.submit_attempts_failed);
  std::printf("| acknowledged jobs | %d (jobs listed: %d) |\n", r.acknowledged, r.jobs_listed);
  std::printf("| lost / duplicated / result differs | %d / %d / %d |\n", r.lost, r.duplicated,
              r.wrong_result);
  std::printf("| most attempts of one job | %d |\n", r.most_attempts);
  std::printf("| SIGTERM with a job running: exit | %d after %.2f s (grace %.1f s) |\n",
              r.sigterm_exit_code, r.sigterm_exit_s, options.shutdown_grace_s);
  for (const std::string& p : r.problems) std::printf("problem: %s\n", p.c_str());
}

}  // namespace luxbound::service::testing
