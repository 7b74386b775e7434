// A server log read through a FIFO instead of a regular file: writes to a FIFO are not
// subject to the server's RLIMIT_FSIZE, so its log lines survive a simulated full disk.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

namespace luxbound::service::testing {

class FifoLog {
 public:
  explicit FifoLog(std::string path) : path_(std::move(path)) {
    mkfifo(path_.c_str(), 0600);
    // Read-write: the open does not wait for a writer and reads never see an end of file.
    fd_ = open(path_.c_str(), O_RDWR | O_CLOEXEC);
    reader_ = std::thread([this] { read_loop(); });
  }
  ~FifoLog() {
    stop_ = true;
    reader_.join();
    close(fd_);
  }
  FifoLog(const FifoLog&) = delete;
  FifoLog& operator=(const FifoLog&) = delete;

  const std::string& path() const { return path_; }
  std::string text() const {
    std::lock_guard lock(mu_);
    return text_;
  }

 private:
  void read_loop() {
    char buffer[4096];
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 50) <= 0) continue;
      const ssize_t n = read(fd_, buffer, sizeof buffer);
      if (n <= 0) continue;
      std::lock_guard lock(mu_);
      text_.append(buffer, static_cast<size_t>(n));
    }
  }

  std::string path_;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  mutable std::mutex mu_;
  std::string text_;
  std::thread reader_;
};

}  // namespace luxbound::service::testing
