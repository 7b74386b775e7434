// Measures the numbers in server/service/README.md against the real luxbound-server:
//   job throughput and SubmitJob latency with 20 concurrent clients submitting tiny jobs,
//   SubmitJob latency of a single client, and restart recovery after kill -9 (server start
//   to "listening on", and to the re-queued job RUNNING again).
// Usage: luxbound-service-measure [RUNS]   (default 3 runs of each; prints a markdown table)
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "server/api/demo_scene.h"
#include "service/client_load.h"
#include "service/grpc_test_client.h"
#include "service/server_process.h"
#include "service/test_scenes.h"

namespace {

namespace t = luxbound::service::testing;
using luxbound::v1::Job;
using Clock = std::chrono::steady_clock;

constexpr const char* kServer = LUXBOUND_SERVER_PATH;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string fresh_dir(const std::string& name) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("luxbound_measure_" + std::to_string(getpid()) + "_" + name))
                              .string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::unique_ptr<t::ServerProcess> start(const std::string& dir,
                                        const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"--listen",    "127.0.0.1:0", "--data-dir",
                                   dir + "/data", "--log-level", "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  auto server = t::ServerProcess::start(kServer, args, dir + "/server.log");
  if (server == nullptr) {
    std::fprintf(stderr, "luxbound-server did not start (log: %s/server.log)\n", dir.c_str());
    std::exit(1);
  }
  return server;
}

void stop(t::ServerProcess& server) {
  server.signal(SIGTERM);
  server.wait();
}

struct Stats {
  std::vector<double> values;
  double median() const { return t::percentile(values, 0.5); }
};

void measure_load(int runs, int workers) {
  Stats throughput, p50, p99;
  for (int run = 0; run < runs; ++run) {
    const std::string dir = fresh_dir("load" + std::to_string(run));
    auto server = start(dir, {"--workers", std::to_string(workers), "--threads-per-job", "1"});
    const t::LoadResult load =
        t::run_clients(server->address(), 20, 5, t::tiny_scene(), t::loose_targets());
    if (load.succeeded != 100) std::fprintf(stderr, "only %d jobs succeeded\n", load.succeeded);
    throughput.values.push_back(load.succeeded / load.seconds);
    p50.values.push_back(1e3 * t::percentile(load.submit_seconds, 0.5));
    p99.values.push_back(1e3 * t::percentile(load.submit_seconds, 0.99));
    stop(*server);
    std::filesystem::remove_all(dir);
  }
  std::printf("| 20 clients x 5 tiny jobs, %d worker(s): throughput | %.0f jobs/s |\n", workers,
              throughput.median());
  std::printf(
      "| 20 clients x 5 tiny jobs, %d worker(s): SubmitJob median / p99 | %.1f / %.1f ms |\n",
      workers, p50.median(), p99.median());
}

void measure_single_client(int runs) {
  std::vector<double> all;
  for (int run = 0; run < runs; ++run) {
    const std::string dir = fresh_dir("single" + std::to_string(run));
    auto server = start(dir, {"--workers", "1"});
    auto stub = t::make_stub(server->address());
    for (int i = 0; i < 100; ++i) {
      Job job;
      const auto t0 = Clock::now();
      if (t::submit(*stub, t::tiny_scene(), t::loose_targets(), &job).ok())
        all.push_back(since(t0));
    }
    stop(*server);
    std::filesystem::remove_all(dir);
  }
  std::printf(
      "| 1 client, 100 sequential tiny submissions: SubmitJob median / p99 | %.1f / %.1f ms |\n",
      1e3 * t::percentile(all, 0.5), 1e3 * t::percentile(all, 0.99));
}

void measure_recovery(int runs) {
  Stats listening, running;
  for (int run = 0; run < runs; ++run) {
    const std::string dir = fresh_dir("recovery" + std::to_string(run));
    auto server = start(dir, {"--workers", "1"});
    auto stub = t::make_stub(server->address());
    Job slow;
    if (!t::submit(*stub, luxbound::api::demo_office_scene(), t::slow_targets(60), &slow).ok()) {
      std::exit(1);
    }
    t::wait_for_state(*stub, slow.name(), Job::RUNNING);
    server->signal(SIGKILL);
    server->wait();
    server.reset();

    const auto t0 = Clock::now();
    server = start(dir, {"--workers", "1"});
    listening.values.push_back(since(t0));
    stub = t::make_stub(server->address());
    for (;;) {  // as fast as GetJob answers
      if (t::get_job(*stub, slow.name()).state() == Job::RUNNING) break;
      if (since(t0) > 30) std::exit(1);
    }
    running.values.push_back(since(t0));
    grpc::ClientContext context;
    luxbound::v1::CancelJobRequest cancel;
    cancel.set_name(slow.name());
    Job job;
    stub->CancelJob(&context, cancel, &job);
    stop(*server);
    std::filesystem::remove_all(dir);
  }
  std::printf("| restart after kill -9: process start to `listening on` | %.0f ms |\n",
              1e3 * listening.median());
  std::printf("| restart after kill -9: process start to the re-queued job RUNNING | %.0f ms |\n",
              1e3 * running.median());
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::printf("| measurement (median of %d runs) | value |\n|---|---|\n", runs);
  measure_load(runs, 1);
  measure_load(runs, 2);
  measure_single_client(runs);
  measure_recovery(runs);
  return 0;
}
