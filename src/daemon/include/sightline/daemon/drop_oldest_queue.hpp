#pragma once
// A single-producer single-consumer queue that never blocks its producer and, when the consumer
// falls behind, sheds the OLDEST items (counted), so the consumer always works on fresh data.
//
// Boost.Lockfree's spsc_queue only lets the consumer pop, so the producer cannot evict the
// oldest item itself. Instead every item carries a sequence number, and the producer keeps the
// logical depth at `capacity` by advancing an atomic "drop below" mark; the consumer discards
// items under the mark as it meets them. The physical ring has `capacity` slack slots on top so
// that the producer can keep pushing while the consumer catches up; only a consumer that is
// completely stalled for `capacity` more items makes the producer reject the newest (also
// counted). All storage is allocated in the constructor.

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace sightline::daemon {

struct QueueCounters {
  std::uint64_t pushed = 0;          // accepted by push()
  std::uint64_t popped = 0;          // handed to the consumer
  std::uint64_t dropped_oldest = 0;  // shed by the consumer because newer items displaced them
  std::uint64_t rejected = 0;        // newest refused: the consumer was stalled (ring full)
  std::size_t depth = 0;             // items waiting (approximate while both sides run)
  std::uint64_t drops() const { return dropped_oldest + rejected; }
};

template <class T>
class DropOldestQueue {
 public:
  explicit DropOldestQueue(std::size_t capacity)
      : capacity_(capacity == 0 ? 1 : capacity), ring_(2 * capacity_) {
    touch_every_slot();
  }

  DropOldestQueue(const DropOldestQueue&) = delete;
  DropOldestQueue& operator=(const DropOldestQueue&) = delete;

  std::size_t capacity() const { return capacity_; }

  // Producer side. Wait-free; returns false only when the item itself was rejected.
  bool push(const T& value) {
    const std::uint64_t seq = next_seq_;
    if (!ring_.push(Slot{seq, value})) {
      rejected_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    ++next_seq_;
    pushed_.fetch_add(1, std::memory_order_relaxed);
    // Only after the push succeeded: a rejected item must not displace anything.
    const std::uint64_t oldest_live = consumer_next_.load(std::memory_order_acquire);
    if (seq >= oldest_live + capacity_) {
      raise_mark(seq + 1 - capacity_);  // keep the newest `capacity` items, this one included
    }
    return true;
  }

  // Consumer side. Calls fn(const T&) on the oldest live item in place (no copy) and returns
  // true, or returns false when nothing is waiting.
  template <class Fn>
  bool consume_one(Fn&& fn) {
    bool delivered = false;
    while (!delivered) {
      const std::uint64_t mark = drop_below_.load(std::memory_order_acquire);
      const bool got = ring_.consume_one([&](const Slot& slot) {
        consumer_next_.store(slot.seq + 1, std::memory_order_release);
        if (slot.seq < mark) {
          dropped_oldest_.fetch_add(1, std::memory_order_relaxed);
          return;
        }
        fn(slot.value);
        delivered = true;
      });
      if (!got) return false;
    }
    popped_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  bool pop(T& out) {
    return consume_one([&](const T& value) { out = value; });
  }

  // Any thread: relaxed snapshot for metrics.
  QueueCounters counters() const {
    QueueCounters c;
    c.pushed = pushed_.load(std::memory_order_relaxed);
    c.popped = popped_.load(std::memory_order_relaxed);
    c.dropped_oldest = dropped_oldest_.load(std::memory_order_relaxed);
    c.rejected = rejected_.load(std::memory_order_relaxed);
    const std::uint64_t gone = c.popped + c.dropped_oldest;
    c.depth = c.pushed > gone ? static_cast<std::size_t>(c.pushed - gone) : 0;
    if (c.depth > capacity_) c.depth = capacity_;  // items under the mark are not waiting
    return c;
  }

 private:
  struct Slot {
    std::uint64_t seq;
    T value;
  };

  // Fills the ring once and empties it, before any thread uses it: the ring's storage is
  // allocated unconstructed, and its pages would otherwise be faulted in one by one as the
  // indices first go round, mid-mission (resident memory creeping up for the first lap, and a
  // page fault now and then in the real-time loop).
  void touch_every_slot() {
    if constexpr (std::is_default_constructible_v<T>) {
      while (ring_.push(Slot{0, T{}})) {
      }
      ring_.consume_all([](const Slot&) {});
    }
  }

  void raise_mark(std::uint64_t mark) {
    // Only the producer writes the mark, so a plain compare-then-store is enough.
    if (mark > drop_below_.load(std::memory_order_relaxed)) {
      drop_below_.store(mark, std::memory_order_release);
    }
  }

  std::size_t capacity_;
  boost::lockfree::spsc_queue<Slot> ring_;
  std::uint64_t next_seq_ = 0;  // producer-owned
  alignas(64) std::atomic<std::uint64_t> drop_below_{0};
  alignas(64) std::atomic<std::uint64_t> consumer_next_{0};
  alignas(64) std::atomic<std::uint64_t> pushed_{0};
  std::atomic<std::uint64_t> rejected_{0};
  alignas(64) std::atomic<std::uint64_t> popped_{0};
  std::atomic<std::uint64_t> dropped_oldest_{0};
};

}  // namespace sightline::daemon
