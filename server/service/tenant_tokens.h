// The bearer tokens the server accepts (--tokens FILE): one line per token, a tenant name
// and the SHA-256 of the token in hex,
//
//   # tenant   sha256 of the token (e.g. printf %s "$TOKEN" | sha256sum)
//   acme       5e884898da28047151d0e56f8dc6292773603d0d6aabbdd62a11ef721d1542d8
//
// Blank lines and lines starting with '#' are skipped; a tenant may have several tokens
// (rotation). The table is replaced as a whole by reload(): a file that does not parse
// leaves the previous table in force. Thread-safe.
#pragma once

#include <sys/stat.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "server/service/token_hash.h"

namespace luxbound::service {

struct TenantToken {
  std::string tenant;
  TokenHash hash;
};

// Tenant names: 1 to this many of [A-Za-z0-9._-].
inline constexpr size_t kMaxTenantNameLength = 64;

// The entries of a tokens file's text. INVALID_ARGUMENT naming `path`, the line and what is
// wrong with it (never the line itself: it may hold a pasted token).
absl::StatusOr<std::vector<TenantToken>> parse_tokens(std::string_view text, std::string_view path);

class TenantTokens {
 public:
  // Reads `path`; its errors (unreadable, a bad line) are the server's start-up errors.
  static absl::StatusOr<std::unique_ptr<TenantTokens>> load(const std::string& path);

  // Reads the file again. On error the previous tokens stay in force.
  absl::Status reload();
  // reload() if the file's identity, size or modification time changed since the last
  // read (a Kubernetes secret update swaps a symlink: the identity changes). Returns
  // whether it reloaded, or the reload's error.
  absl::StatusOr<bool> reload_if_changed();

  // The tenant whose token this is, comparing every stored hash in constant time.
  std::optional<std::string> tenant_of(std::string_view token) const;

  const std::string& path() const { return path_; }
  size_t size() const;

 private:
  explicit TenantTokens(std::string path) : path_(std::move(path)) {}
  struct FileStamp {
    dev_t device = 0;
    ino_t inode = 0;
    off_t size = -1;
    timespec modified{};
    bool operator==(const FileStamp& other) const;
  };
  absl::StatusOr<FileStamp> stamp() const;

  const std::string path_;
  mutable std::mutex mu_;
  std::shared_ptr<const std::vector<TenantToken>> tokens_;  // replaced whole, under mu_
  FileStamp loaded_;                                        // guarded by mu_
};

}  // namespace luxbound::service
