#pragma once
// Values of the label image shared by ground removal, labeling and the cluster stages.
// Positive values are cluster ids (1-based, dense within a frame).

#include <cstdint>
#include <vector>

namespace sightline::perception {

namespace label {
inline constexpr std::int32_t kNone = 0;  // valid pixel not yet labelled
inline constexpr std::int32_t kGround = -1;
inline constexpr std::int32_t kBackground = -2;  // failed the intensity test (Algorithm 1)
inline constexpr std::int32_t kSpeckle = -3;     // component below min_cluster_points
inline constexpr std::int32_t kOverflow = -4;    // more components than max_clusters
inline constexpr std::int32_t kEmpty = -5;       // no return in this pixel
}  // namespace label

// A FIFO of pixel indices with capacity fixed at construction. Every BFS here pushes a pixel
// at most once per pass, so a capacity of rows*cols never overflows; push() reports it anyway.
class PixelQueue {
 public:
  explicit PixelQueue(std::size_t capacity) : items_(capacity) {}
  void clear() { head_ = tail_ = size_ = 0; }
  bool push(std::int32_t v) {
    if (size_ == items_.size()) return false;
    items_[tail_] = v;
    tail_ = tail_ + 1 == items_.size() ? 0 : tail_ + 1;
    ++size_;
    return true;
  }
  std::int32_t pop() {
    const std::int32_t v = items_[head_];
    head_ = head_ + 1 == items_.size() ? 0 : head_ + 1;
    --size_;
    return v;
  }
  bool empty() const { return size_ == 0; }
  std::size_t capacity() const { return items_.size(); }

 private:
  std::vector<std::int32_t> items_;
  std::size_t head_ = 0;
  std::size_t tail_ = 0;
  std::size_t size_ = 0;
};

}  // namespace sightline::perception
