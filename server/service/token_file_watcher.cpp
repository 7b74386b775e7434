#include "server/service/token_file_watcher.h"

#include "server/service/service_limits.h"
#include "spdlog/spdlog.h"

namespace luxbound::service {

void reload_and_log(TenantTokens& tokens, const char* why) {
  if (absl::Status s = tokens.reload(); !s.ok()) {
    spdlog::error("tokens file not reloaded ({}): {}; the previous {} token(s) stay in force", why,
                  std::string(s.message()), tokens.size());
    return;
  }
  spdlog::info("tokens file {} reloaded ({}): {} token(s)", tokens.path(), why, tokens.size());
}

TokenFileWatcher::TokenFileWatcher(TenantTokens* tokens) : tokens_(tokens) {
  thread_ = std::thread([this] { run(); });
}

TokenFileWatcher::~TokenFileWatcher() { stop(); }

void TokenFileWatcher::stop() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  stop_requested_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void TokenFileWatcher::run() {
  std::unique_lock lock(mu_);
  bool missing_logged = false;
  while (!stop_requested_.wait_for(lock, absl::ToChronoMicroseconds(kTokenFilePollInterval),
                                   [this] { return stopping_; })) {
    lock.unlock();
    absl::StatusOr<bool> reloaded = tokens_->reload_if_changed();
    if (!reloaded.ok()) {
      // A vanished file (mid-update) keeps the tokens; say so once, not every second.
      if (!missing_logged) {
        spdlog::error("tokens file not reloaded: {}; the previous {} token(s) stay in force",
                      std::string(reloaded.status().message()), tokens_->size());
      }
      missing_logged = absl::IsNotFound(reloaded.status());
    } else {
      missing_logged = false;
      if (*reloaded) {
        spdlog::info("tokens file {} changed: reloaded, {} token(s)", tokens_->path(),
                     tokens_->size());
      }
    }
    lock.lock();
  }
}

}  // namespace luxbound::service
