#include "server/service/job_id.h"

#include <algorithm>
#include <random>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace luxbound::service {
namespace {

// A char array, not a std::string_view: absl::StrCat takes only absl::string_view here.
constexpr char kPrefix[] = "jobs/";
constexpr size_t kPrefixLength = sizeof(kPrefix) - 1;

bool is_lower_hex(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); }

}  // namespace

std::string new_job_id() {
  // One generator per thread, seeded from the OS: ids are unpredictable across restarts.
  thread_local std::mt19937_64 generator = [] {
    std::random_device device;
    std::seed_seq seed{device(), device(), device(), device()};
    return std::mt19937_64(seed);
  }();
  return absl::StrFormat("%016x", generator());
}

std::string job_name(std::string_view id) { return absl::StrCat(kPrefix, std::string(id)); }

absl::Status job_not_found(std::string_view id) {
  return absl::NotFoundError(absl::StrCat(job_name(id), " not found"));
}

absl::StatusOr<std::string> job_id_from_name(std::string_view name) {
  const bool ok = name.size() == kPrefixLength + kJobIdLength && name.starts_with(kPrefix) &&
                  std::all_of(name.begin() + kPrefixLength, name.end(), is_lower_hex);
  if (!ok) {
    const std::string shown(name.substr(0, 64));
    return absl::InvalidArgumentError(
        absl::StrCat("\"", shown, name.size() > 64 ? "..." : "",
                     "\" is not a job name (\"jobs/\" and 16 lowercase hexadecimal digits)"));
  }
  return std::string(name.substr(kPrefixLength));
}

}  // namespace luxbound::service
