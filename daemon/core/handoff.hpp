// The two ways aloftd's threads hand each other data (daemon/README.md, "Threads": no thread
// waits on another's computation): Latest<T>, the newest immutable snapshot (belief, plan,
// vehicle state), and Inbox<T>, a bounded queue of messages to be taken in order (sensor frames),
// which drops its oldest entry when full and counts it. Each holds its lock only to move a
// pointer or a message; any thread may call either side.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

namespace aloft::daemon {

template <typename T>
class Latest {
 public:
  void publish(std::shared_ptr<const T> value) {
    const std::lock_guard lock(mutex_);
    value_ = std::move(value);
    ++version_;
  }
  std::shared_ptr<const T> get() const {
    const std::lock_guard lock(mutex_);
    return value_;
  }
  // How many times publish has been called: a reader compares it to know something is new.
  std::uint64_t version() const {
    const std::lock_guard lock(mutex_);
    return version_;
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const T> value_;
  std::uint64_t version_ = 0;
};

template <typename T>
class Inbox {
 public:
  explicit Inbox(std::size_t capacity) : capacity_(capacity) {
    if (capacity == 0) throw std::invalid_argument("Inbox: capacity must be > 0");
  }

  // Full: the oldest entry goes (the freshest data matters most) and is counted as a drop.
  void push(T value) {
    const std::lock_guard lock(mutex_);
    if (queue_.size() == capacity_) {
      queue_.pop_front();
      ++drops_;
    }
    queue_.push_back(std::move(value));
  }

  // Everything waiting, oldest first.
  std::vector<T> take_all() {
    std::deque<T> taken;
    {
      const std::lock_guard lock(mutex_);
      taken.swap(queue_);
    }
    return {std::make_move_iterator(taken.begin()), std::make_move_iterator(taken.end())};
  }

  std::int64_t drops() const {
    const std::lock_guard lock(mutex_);
    return drops_;
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<T> queue_;
  std::int64_t drops_ = 0;
};

}  // namespace aloft::daemon
