// luxbound-load: a load generator against the real luxbound-server on loopback (bench/README.md).
// 1. For each client count N: a fresh server; N concurrent clients (one connection and thread
//    each) submit tiny jobs and watch each to its end, for a few rounds; prints submit latency
//    p50/p99, jobs/s, errors, the server's peak threads and its resident memory after each
//    round (growth from round to round would be a leak).
// 2. For each stream count M: M WatchJob streams on one RUNNING job at once (the client's
//    callback streams: no generator thread per stream); prints how many the server held, its
//    threads and memory while holding them, and whether all of them ended when the job was
//    cancelled.
// Bounded: a fixed number of requests, every RPC with a deadline, and --max-seconds for the
// whole run, after which it kills the server and exits with status 2.
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "load/server_sampler.h"
#include "load/stream_hold.h"
#include "server/api/demo_scene.h"
#include "service/client_load.h"
#include "service/grpc_test_client.h"
#include "service/server_process.h"
#include "service/test_scenes.h"

namespace {

namespace t = luxbound::service::testing;
namespace load = luxbound::load;
using luxbound::v1::Job;

std::atomic<pid_t> g_server_pid{0};

struct Flags {
  std::string server = LUXBOUND_SERVER_PATH;
  std::vector<int> clients = {10, 50, 200};
  int jobs_per_client = 2;
  int rounds = 3;
  std::vector<int> streams = {100, 500, 1000, 2000};
  int workers = 2;
  bool watch_queued = false;
  double max_seconds = 600;
};

double mib(int64_t bytes) { return static_cast<double>(bytes) / (1 << 20); }

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("luxbound_load_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::unique_ptr<t::ServerProcess> start_server(const Flags& flags, const std::string& dir) {
  auto server = t::ServerProcess::start(
      flags.server,
      {"--listen", "127.0.0.1:0", "--data-dir", dir + "/data", "--log-level", "warn", "--workers",
       std::to_string(flags.workers), "--threads-per-job", "1"},
      dir + "/server.log");
  if (server == nullptr) {
    std::fprintf(stderr, "luxbound-server did not start (log: %s/server.log)\n", dir.c_str());
    std::exit(1);
  }
  g_server_pid = server->pid();
  return server;
}

void stop_server(std::unique_ptr<t::ServerProcess>& server, const std::string& dir) {
  server->signal(SIGTERM);
  server->wait();
  server.reset();
  g_server_pid = 0;
  std::filesystem::remove_all(dir);
}

// Kills the server and ends the run once the time limit passes.
void start_watchdog(double seconds) {
  std::thread([seconds] {
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int64_t>(1e3 * seconds)));
    std::fprintf(stderr, "luxbound-load: --max-seconds %.0f reached; stopping\n", seconds);
    if (const pid_t pid = g_server_pid.load(); pid > 0) kill(pid, SIGKILL);
    _exit(2);
  }).detach();
}

void client_load(const Flags& flags) {
  std::printf(
      "| clients | jobs | errors | submit p50 / p99 | jobs/s | server threads, peak | server "
      "RSS after each round | server RSS, peak |\n|---:|---:|---:|---:|---:|---:|---|---:|\n");
  for (const int clients : flags.clients) {
    const std::string dir = fresh_dir("clients" + std::to_string(clients));
    auto server = start_server(flags, dir);
    std::vector<double> submit_seconds;
    int submitted = 0, succeeded = 0;
    std::vector<std::string> failures;
    double seconds = 0;
    std::string rss_rounds;
    load::ServerSampler sampler(server->pid());
    for (int round = 0; round < flags.rounds; ++round) {
      const t::LoadResult result = t::run_clients(server->address(), clients, flags.jobs_per_client,
                                                  t::tiny_scene(), t::loose_targets());
      submitted += result.submitted;
      succeeded += result.succeeded;
      seconds += result.seconds;
      submit_seconds.insert(submit_seconds.end(), result.submit_seconds.begin(),
                            result.submit_seconds.end());
      failures.insert(failures.end(), result.failures.begin(), result.failures.end());
      char rss[32];
      std::snprintf(rss, sizeof rss, "%s%.0f", round ? " / " : "",
                    mib(load::read_proc_status(server->pid()).rss_bytes));
      rss_rounds += rss;
    }
    const int jobs = clients * flags.jobs_per_client * flags.rounds;
    const int errors = static_cast<int>(failures.size()) + (jobs - submitted);
    std::printf("| %d | %d | %d | %.1f / %.1f ms | %.0f | %d | %s MiB | %.0f MiB |\n", clients,
                jobs, errors, 1e3 * t::percentile(submit_seconds, 0.5),
                1e3 * t::percentile(submit_seconds, 0.99), succeeded / seconds,
                sampler.peak_threads(), rss_rounds.c_str(), mib(sampler.peak_rss_bytes()));
    for (size_t i = 0; i < failures.size() && i < 5; ++i) {
      std::fprintf(stderr, "  error: %s\n", failures[i].c_str());
    }
    std::fflush(stdout);
    stop_server(server, dir);
  }
}

void stream_capacity(const Flags& flags) {
  std::printf(
      "\n| WatchJob streams opened | held | ended with the cancel | errors | time to hold all | "
      "server threads | server RSS | poller CPU |\n|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const std::string dir = fresh_dir("streams");
  auto server = start_server(flags, dir);
  auto stub = t::make_stub(server->address());
  // The office with a target it cannot meet: RUNNING until cancelled.
  const auto start_slow_job = [&](Job* job) {
    const grpc::Status submitted =
        t::submit(*stub, luxbound::api::demo_office_scene(), t::slow_targets(3600), job);
    if (submitted.ok() &&
        t::wait_for_state(*stub, job->name(), Job::RUNNING, 60).state() == Job::RUNNING) {
      return true;
    }
    std::printf("| the job to watch did not start: %s |\n", submitted.error_message().c_str());
    return false;
  };
  Job busy;  // --watch-queued: keeps the one worker busy, so that the watched jobs stay QUEUED
  if (flags.watch_queued && !start_slow_job(&busy)) return;
  for (const int streams : flags.streams) {
    Job job;
    if (flags.watch_queued) {
      if (!t::submit(*stub, luxbound::api::demo_office_scene(), t::slow_targets(3600), &job).ok()) {
        break;
      }
    } else if (!start_slow_job(&job)) {
      break;
    }
    const load::StreamHold hold =
        load::hold_streams(server->address(), server->pid(), job.name(), streams, 30);
    const bool alive = load::read_proc_status(server->pid()).alive;
    char poller_cpu[32] = "-";
    if (hold.poller_cpu_share >= 0) {
      std::snprintf(poller_cpu, sizeof poller_cpu, "%.1f%%", 100 * hold.poller_cpu_share);
    }
    std::printf("| %d | %d | %d | %d | %.2f s | %d | %.0f MiB | %s |%s\n", streams, hold.held,
                hold.ended_cancelled, hold.error_count, hold.seconds_to_hold,
                hold.server_while_held.threads, mib(hold.server_while_held.rss_bytes), poller_cpu,
                alive ? "" : " **the server died**");
    for (const std::string& error : hold.errors) std::fprintf(stderr, "  %s\n", error.c_str());
    std::fflush(stdout);
    if (!alive) return;
  }
  stop_server(server, dir);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"luxbound-load: load and WatchJob stream capacity of a luxbound-server"};
  Flags flags;
  app.add_option("--server", flags.server, "the luxbound-server binary");
  app.add_option("--clients", flags.clients, "client counts, one run each")->delimiter(',');
  app.add_option("--jobs-per-client", flags.jobs_per_client, "jobs each client submits a round");
  app.add_option("--rounds", flags.rounds, "rounds per client count (memory after each)");
  app.add_option("--streams", flags.streams, "WatchJob stream counts to try (0: none)")
      ->delimiter(',');
  app.add_option("--workers", flags.workers, "the server's --workers");
  app.add_flag("--watch-queued", flags.watch_queued,
               "watch a QUEUED job (no progress to send) instead of a RUNNING one; sets "
               "--workers 1");
  app.add_option("--max-seconds", flags.max_seconds, "stop everything after this long");
  CLI11_PARSE(app, argc, argv);
  std::erase_if(flags.streams, [](int streams) { return streams <= 0; });
  if (flags.watch_queued) flags.workers = 1;
  start_watchdog(flags.max_seconds);
  client_load(flags);
  if (!flags.streams.empty()) stream_capacity(flags);
  return 0;
}
