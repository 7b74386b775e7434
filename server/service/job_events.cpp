#include "server/service/job_events.h"

#include <chrono>

namespace luxbound::service {

JobEvents::Subscription JobEvents::subscribe(std::string_view id) {
  std::lock_guard lock(mu_);
  // Forget channels whose watchers have all gone (publish forgets only those it meets).
  std::erase_if(channels_, [](const auto& entry) { return entry.second.expired(); });
  auto it = channels_.find(id);
  std::shared_ptr<Channel> channel = it == channels_.end() ? nullptr : it->second.lock();
  if (channel == nullptr) {
    channel = std::make_shared<Channel>();
    channel->closed = closed_;
    channels_.insert_or_assign(std::string(id), channel);
  }
  std::lock_guard channel_lock(channel->mu);
  return Subscription(channel, channel->version);
}

void JobEvents::publish(std::string_view id, const luxbound::v1::Job& job) {
  std::shared_ptr<Channel> channel;
  std::shared_ptr<const Listener> listener;
  {
    std::lock_guard lock(mu_);
    listener = listener_;
    auto it = channels_.find(id);
    if (it == channels_.end()) return;
    channel = it->second.lock();
    if (channel == nullptr) {  // every watcher has gone
      channels_.erase(it);
      return;
    }
  }
  {
    std::lock_guard lock(channel->mu);
    channel->latest = job;
    ++channel->version;
  }
  channel->changed.notify_all();
  if (listener != nullptr) (*listener)(id);
}

void JobEvents::close() {
  std::shared_ptr<const Listener> listener;
  {
    std::lock_guard lock(mu_);
    closed_ = true;
    listener = listener_;
    for (auto& [id, weak] : channels_) {
      if (std::shared_ptr<Channel> channel = weak.lock()) {
        {
          std::lock_guard channel_lock(channel->mu);
          channel->closed = true;
        }
        channel->changed.notify_all();
      }
    }
  }
  if (listener != nullptr) (*listener)("");
}

void JobEvents::set_listener(Listener listener) {
  std::lock_guard lock(mu_);
  listener_ = listener == nullptr ? nullptr : std::make_shared<const Listener>(std::move(listener));
}

JobEvents::Subscription::Wait JobEvents::Subscription::wait(absl::Duration timeout,
                                                            luxbound::v1::Job* job) {
  std::unique_lock lock(channel_->mu);
  const bool woke = channel_->changed.wait_for(lock, absl::ToChronoMicroseconds(timeout), [&] {
    return channel_->closed || channel_->version != seen_;
  });
  if (!woke) return Wait::kTimeout;
  if (channel_->version != seen_) {  // an event before the close is still delivered
    seen_ = channel_->version;
    *job = channel_->latest;
    return Wait::kEvent;
  }
  return Wait::kClosed;
}

JobEvents::Subscription::Wait JobEvents::Subscription::poll(luxbound::v1::Job* job) {
  std::lock_guard lock(channel_->mu);
  if (channel_->version != seen_) {
    seen_ = channel_->version;
    *job = channel_->latest;
    return Wait::kEvent;
  }
  return channel_->closed ? Wait::kClosed : Wait::kTimeout;
}

}  // namespace luxbound::service
