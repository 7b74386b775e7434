// Reloads the tokens file when it changes (checked every kTokenFilePollInterval), so that
// adding or revoking a token needs no restart; SIGHUP reloads at once (server/main.cpp).
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

#include "server/service/tenant_tokens.h"

namespace luxbound::service {

// Reloads and logs the outcome (the count of tokens, never a token or a hash); a bad file
// leaves the previous tokens in force and logs why. `why` says what triggered it.
void reload_and_log(TenantTokens& tokens, const char* why);

class TokenFileWatcher {
 public:
  explicit TokenFileWatcher(TenantTokens* tokens);
  ~TokenFileWatcher();  // stop()
  TokenFileWatcher(const TokenFileWatcher&) = delete;
  TokenFileWatcher& operator=(const TokenFileWatcher&) = delete;

  void stop();

 private:
  void run();

  TenantTokens* tokens_;
  std::mutex mu_;
  std::condition_variable stop_requested_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace luxbound::service
