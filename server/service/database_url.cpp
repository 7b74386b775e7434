#include "server/service/database_url.h"

#include <libpq-fe.h>

#include <map>
#include <memory>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace luxbound::service {
namespace {

// The URL's options by keyword (only those it sets); nullopt-like empty map plus `error` if
// libpq cannot parse it.
std::map<std::string, std::string> parse(const std::string& url, std::string* error) {
  char* message = nullptr;
  std::unique_ptr<PQconninfoOption, decltype(&PQconninfoFree)> options(
      PQconninfoParse(url.c_str(), &message), &PQconninfoFree);
  std::map<std::string, std::string> set;
  if (options == nullptr) {
    // libpq's message may quote the URL (and so a password in it): say only that it failed.
    *error = "is not a PostgreSQL URL that libpq can parse";
    PQfreemem(message);
    return set;
  }
  for (const PQconninfoOption* o = options.get(); o->keyword != nullptr; ++o) {
    if (o->val != nullptr && *o->val != 0) set[o->keyword] = o->val;
  }
  return set;
}

}  // namespace

bool is_database_url(const std::string& url) {
  return absl::StartsWith(url, "postgresql://") || absl::StartsWith(url, "postgres://");
}

absl::Status check_database_url(const std::string& url) {
  if (!is_database_url(url)) {
    return absl::InvalidArgumentError(
        "--store: expected \"sqlite\" or a postgresql:// URL (postgresql://HOST[:PORT]/DATABASE"
        "?user=USER)");
  }
  std::string error;
  const std::map<std::string, std::string> options = parse(url, &error);
  if (!error.empty()) return absl::InvalidArgumentError(absl::StrCat("--store: the URL ", error));
  if (options.count("password") != 0) {
    return absl::InvalidArgumentError(
        "--store: the URL carries a password; remove it and give the password in the "
        "PGPASSWORD environment variable or a password file (PGPASSFILE, ~/.pgpass, or "
        "passfile= in the URL), so that it never shows on the command line or in logs");
  }
  return absl::OkStatus();
}

std::string describe_database_url(const std::string& url) {
  std::string error;
  std::map<std::string, std::string> options = parse(url, &error);
  if (!error.empty()) return "postgresql (unparsable URL)";
  auto get = [&](const char* key, const char* fallback) {
    auto it = options.find(key);
    return it == options.end() ? std::string(fallback) : it->second;
  };
  return absl::StrCat("postgresql database ", get("dbname", "(PGDATABASE or the user name)"),
                      " on ", get("host", "(PGHOST or the local socket)"), ":", get("port", "5432"),
                      " as ", get("user", "(PGUSER or the login name)"));
}

}  // namespace luxbound::service
