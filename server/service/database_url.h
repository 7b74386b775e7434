// The PostgreSQL store's address as given to --store: a postgresql:// (or postgres://) URL
// that libpq understands. Never with a password: that comes from PGPASSWORD or a password
// file (PGPASSFILE, ~/.pgpass, or passfile= in the URL), so that it shows neither on the
// command line (ps, /proc/PID/cmdline) nor in the logs.
#pragma once

#include <string>

#include "absl/status/status.h"

namespace luxbound::service {

// Whether `url` names a PostgreSQL store.
bool is_database_url(const std::string& url);

// INVALID_ARGUMENT (naming --store, never quoting a password) for a URL that libpq cannot
// parse or that carries a password.
absl::Status check_database_url(const std::string& url);

// "postgresql database D on H:P as U" for the logs (libpq's defaults where the URL is silent).
std::string describe_database_url(const std::string& url);

}  // namespace luxbound::service
