#include "hub.hpp"

namespace aloft::view {

std::vector<std::string> Hub::channel_names() const {
  std::lock_guard lock(mutex_);
  return state_.channel_names();
}

void Hub::feed(const std::string& channel, const void* data, std::size_t size, std::int64_t utime) {
  std::lock_guard lock(mutex_);
  state_.apply(channel, data, size, utime);
  changed();  // an invalid message changes the health the page shows, too
}

void Hub::start_replay(std::vector<LogEvent> events) {
  std::lock_guard lock(mutex_);
  state_.clear();
  replay_.emplace(std::move(events));
  changed();
}

bool Hub::replaying() const {
  std::lock_guard lock(mutex_);
  return replay_.has_value();
}

void Hub::tick_replay(double wall_dt_s) {
  std::lock_guard lock(mutex_);
  if (!replay_) return;
  const bool was_playing = replay_->playing();
  const std::vector<const LogEvent*> passed = replay_->advance(wall_dt_s);
  for (const LogEvent* event : passed) {
    state_.apply(event->channel, event->data.data(), event->data.size(), event->utime);
  }
  if (!passed.empty() || was_playing) changed();
}

bool Hub::control_play() {
  std::lock_guard lock(mutex_);
  if (!replay_) return false;
  if (replay_->position_s() >= replay_->duration_s()) {  // at the end: from the start
    replay_->seek(0.0);
    state_.clear();
  }
  replay_->play();
  changed();
  return true;
}

bool Hub::control_pause() {
  std::lock_guard lock(mutex_);
  if (!replay_) return false;
  replay_->pause();
  changed();
  return true;
}

bool Hub::control_seek(double position_s) {
  std::lock_guard lock(mutex_);
  if (!replay_) return false;
  if (replay_->seek(position_s)) state_.clear();
  for (const LogEvent* event : replay_->advance(0.0)) {
    state_.apply(event->channel, event->data.data(), event->data.size(), event->utime);
  }
  changed();
  return true;
}

bool Hub::control_speed(double speed) {
  std::lock_guard lock(mutex_);
  if (!replay_) return false;
  replay_->set_speed(speed);
  changed();
  return true;
}

nlohmann::json Hub::replay_json() const {
  if (!replay_) return nullptr;
  return {{"position_s", replay_->position_s()},
          {"duration_s", replay_->duration_s()},
          {"playing", replay_->playing()},
          {"speed", replay_->speed()}};
}

std::int64_t Hub::clock_utime() const { return replay_ ? replay_->head_utime() : wall_utime_(); }

void Hub::changed() {
  ++version_;
  updated_.notify_all();
}

std::string Hub::state_text() const {
  std::lock_guard lock(mutex_);
  nlohmann::json state = state_.state(clock_utime());
  state["replay"] = replay_json();
  return serialised(state);
}

std::optional<std::string> Hub::next_update(std::uint64_t& seen,
                                            std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  updated_.wait_for(lock, timeout, [&] { return stopped_ || version_ != seen; });
  if (stopped_ || version_ == seen) return std::nullopt;
  seen = version_;
  nlohmann::json update = state_.update(clock_utime());
  update["replay"] = replay_json();
  return serialised(update);
}

void Hub::stop() {
  std::lock_guard lock(mutex_);
  stopped_ = true;
  updated_.notify_all();
}

bool Hub::stopped() const {
  std::lock_guard lock(mutex_);
  return stopped_;
}

}  // namespace aloft::view
