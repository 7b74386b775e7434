// luxbound-fault-run: the kill -9 fault figures of server/service/README.md against the real
// luxbound-server (kill_restart_faults.h). Prints a markdown table; exits 1 if any
// acknowledged job was lost, duplicated or changed, or the SIGTERM did not drain.
// Usage: luxbound-fault-run [--kills N] [--seed S] [--clients C] [--dir DIR]
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "service/kill_restart_faults.h"

int main(int argc, char** argv) {
  namespace t = luxbound::service::testing;
  t::FaultRunOptions options;
  options.server_binary = LUXBOUND_SERVER_PATH;
  std::string dir;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const std::string value = argv[i + 1];
    if (flag == "--kills") {
      options.kills = std::atoi(value.c_str());
    } else if (flag == "--seed") {
      options.seed = static_cast<uint32_t>(std::strtoul(value.c_str(), nullptr, 10));
    } else if (flag == "--clients") {
      options.clients = std::atoi(value.c_str());
    } else if (flag == "--dir") {
      dir = value;
    } else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  if ((argc - 1) % 2 != 0 || options.kills < 0 || options.clients < 1) {
    std::fprintf(stderr,
                 "usage: luxbound-fault-run [--kills N] [--seed S] [--clients C] [--dir DIR]\n");
    return 2;
  }
  if (dir.empty()) {
    dir = (std::filesystem::temp_directory_path() / ("luxbound_faults_" + std::to_string(getpid())))
              .string();
  }
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  options.dir = dir;
  const t::FaultRunReport report = t::run_kill_restart_faults(options);
  t::print_fault_report(options, report);
  std::printf("(data directory and server log in %s)\n", dir.c_str());
  const bool ok = report.problems.empty() && report.lost == 0 && report.duplicated == 0 &&
                  report.wrong_result == 0 && report.sigterm_exit_code == 0;
  return ok ? 0 : 1;
}
