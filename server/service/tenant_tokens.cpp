#include "server/service/tenant_tokens.h"

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <utility>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace luxbound::service {
namespace {

bool is_tenant_char(char c) { return absl::ascii_isalnum(c) || c == '.' || c == '_' || c == '-'; }

absl::Status line_error(std::string_view path, int line, std::string_view what) {
  return absl::InvalidArgumentError(
      absl::StrCat("tokens file ", std::string(path), " line ", line, ": ", std::string(what)));
}

}  // namespace

absl::StatusOr<std::vector<TenantToken>> parse_tokens(std::string_view text,
                                                      std::string_view path) {
  std::vector<TenantToken> tokens;
  int number = 0;
  // absl::string_view is not std::string_view in Debian's Abseil.
  for (absl::string_view line : absl::StrSplit(absl::string_view(text.data(), text.size()), '\n')) {
    ++number;
    line = absl::StripAsciiWhitespace(line);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<absl::string_view> fields =
        absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    if (fields.size() != 2) {
      return line_error(path, number,
                        absl::StrCat("has ", fields.size(),
                                     " fields; expected a tenant and the SHA-256 of its token "
                                     "(64 hex digits)"));
    }
    const std::string_view tenant(fields[0].data(), fields[0].size());
    if (tenant.empty() || tenant.size() > kMaxTenantNameLength ||
        !std::all_of(tenant.begin(), tenant.end(), is_tenant_char)) {
      return line_error(path, number,
                        absl::StrCat("the tenant name must be 1 to ", kMaxTenantNameLength,
                                     " characters of A-Z a-z 0-9 . _ -"));
    }
    const std::optional<TokenHash> hash =
        parse_token_hash(std::string_view(fields[1].data(), fields[1].size()));
    if (!hash) {
      return line_error(path, number,
                        "the second field must be the token's SHA-256 as 64 hex digits "
                        "(printf %s \"$TOKEN\" | sha256sum), not the token itself");
    }
    if (*hash == TokenHash{}) return line_error(path, number, "the all-zero hash is not allowed");
    for (const TenantToken& earlier : tokens) {
      if (earlier.hash == *hash) {
        return line_error(path, number, "repeats the hash of an earlier line");
      }
    }
    tokens.push_back({std::string(tenant), *hash});
  }
  return tokens;
}

bool TenantTokens::FileStamp::operator==(const FileStamp& other) const {
  return device == other.device && inode == other.inode && size == other.size &&
         modified.tv_sec == other.modified.tv_sec && modified.tv_nsec == other.modified.tv_nsec;
}

absl::StatusOr<TenantTokens::FileStamp> TenantTokens::stamp() const {
  struct stat info {};
  if (::stat(path_.c_str(), &info) != 0) {
    return absl::ErrnoToStatus(errno, absl::StrCat("tokens file ", path_));
  }
  return FileStamp{info.st_dev, info.st_ino, info.st_size, info.st_mtim};
}

absl::StatusOr<std::unique_ptr<TenantTokens>> TenantTokens::load(const std::string& path) {
  std::unique_ptr<TenantTokens> tokens(new TenantTokens(path));
  if (absl::Status s = tokens->reload(); !s.ok()) return s;
  return tokens;
}

absl::Status TenantTokens::reload() {
  // The stamp first: a change while reading is seen by the next reload_if_changed().
  absl::StatusOr<FileStamp> before = stamp();
  if (!before.ok()) return before.status();
  std::ifstream in(path_, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) {
    return absl::UnavailableError(absl::StrCat("tokens file ", path_, ": cannot read"));
  }
  absl::StatusOr<std::vector<TenantToken>> parsed = parse_tokens(text.str(), path_);
  std::lock_guard lock(mu_);
  loaded_ = *before;  // a bad file is not re-read until it changes again
  if (!parsed.ok()) return parsed.status();
  tokens_ = std::make_shared<const std::vector<TenantToken>>(*std::move(parsed));
  return absl::OkStatus();
}

absl::StatusOr<bool> TenantTokens::reload_if_changed() {
  absl::StatusOr<FileStamp> now = stamp();
  if (!now.ok()) return now.status();
  {
    std::lock_guard lock(mu_);
    if (*now == loaded_) return false;
  }
  if (absl::Status s = reload(); !s.ok()) return s;
  return true;
}

std::optional<std::string> TenantTokens::tenant_of(std::string_view token) const {
  std::shared_ptr<const std::vector<TenantToken>> tokens;
  {
    std::lock_guard lock(mu_);
    tokens = tokens_;
  }
  const TokenHash hash = sha256(token);
  const TenantToken* found = nullptr;
  for (const TenantToken& entry : *tokens) {  // no early exit: the time does not tell which
    if (same_hash(entry.hash, hash)) found = &entry;
  }
  if (found == nullptr) return std::nullopt;
  return found->tenant;
}

size_t TenantTokens::size() const {
  std::lock_guard lock(mu_);
  return tokens_->size();
}

}  // namespace luxbound::service
