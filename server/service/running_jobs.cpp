#include "server/service/running_jobs.h"

namespace luxbound::service {

std::shared_ptr<RunningJobs::Entry> RunningJobs::add(std::string_view id, RunLease lease) {
  auto entry = std::make_shared<Entry>();
  entry->lease = std::move(lease);
  std::lock_guard lock(mu_);
  entry->cancel = stopping_;
  entries_.insert_or_assign(std::string(id), entry);
  return entry;
}

void RunningJobs::remove(std::string_view id) {
  std::lock_guard lock(mu_);
  if (auto it = entries_.find(id); it != entries_.end()) entries_.erase(it);
}

bool RunningJobs::cancel_by_user(std::string_view id) {
  std::lock_guard lock(mu_);
  auto it = entries_.find(id);
  if (it == entries_.end()) return false;
  it->second->cancel_by_user = true;  // before `cancel`, which the runner may act on at once
  it->second->cancel = true;
  return true;
}

void RunningJobs::cancel_all() {
  std::lock_guard lock(mu_);
  stopping_ = true;
  for (auto& [id, entry] : entries_) entry->cancel = true;
}

std::optional<luxbound::v1::JobProgress> RunningJobs::progress(std::string_view id) {
  std::shared_ptr<Entry> entry;
  {
    std::lock_guard lock(mu_);
    auto it = entries_.find(id);
    if (it == entries_.end()) return std::nullopt;
    entry = it->second;
  }
  std::lock_guard lock(entry->mu);
  return entry->progress;
}

bool RunningJobs::contains(std::string_view id) {
  std::lock_guard lock(mu_);
  return entries_.find(id) != entries_.end();
}

std::vector<std::pair<std::string, std::shared_ptr<RunningJobs::Entry>>> RunningJobs::snapshot() {
  std::lock_guard lock(mu_);
  return {entries_.begin(), entries_.end()};
}

}  // namespace luxbound::service
