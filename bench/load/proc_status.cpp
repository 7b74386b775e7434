#include "load/proc_status.h"

#include <fstream>
#include <sstream>
#include <string>

namespace luxbound::load {

ProcStatus read_proc_status(pid_t pid) {
  ProcStatus status;
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    if (key == "VmRSS:") {
      int64_t kib = 0;
      fields >> kib;
      status.rss_bytes = kib * 1024;
      status.alive = true;
    } else if (key == "Threads:") {
      fields >> status.threads;
    }
  }
  return status;
}

}  // namespace luxbound::load
