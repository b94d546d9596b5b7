#include "sightline/sim/ray_caster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace sightline::sim {

using Eigen::Vector3f;

namespace {

constexpr int kBins = 16;
constexpr std::uint32_t kMaxLeafSize = 4;
constexpr int kMaxDepth = 64;

struct Bounds {
  Vector3f lo = Vector3f::Constant(std::numeric_limits<float>::max());
  Vector3f hi = Vector3f::Constant(std::numeric_limits<float>::lowest());
  void grow(const Vector3f& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Bounds& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  float area() const {
    if (lo.x() > hi.x()) return 0.0F;
    const Vector3f d = hi - lo;
    return 2.0F * (d.x() * d.y() + d.y() * d.z() + d.z() * d.x());
  }
};

Bounds triangle_bounds(const Triangle& t) {
  Bounds b;
  b.grow(t.a);
  b.grow(t.b);
  b.grow(t.c);
  return b;
}

}  // namespace

RayCaster::RayCaster(std::vector<Triangle> triangles) {
  std::vector<Vector3f> centroids(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    centroids[i] = (triangles[i].a + triangles[i].b + triangles[i].c) / 3.0F;
  }
  std::vector<std::uint32_t> order(triangles.size());
  std::iota(order.begin(), order.end(), 0U);
  triangles_ = std::move(triangles);
  nodes_.reserve(2 * triangles_.size() / kMaxLeafSize + 2);
  if (!triangles_.empty()) build(0, static_cast<std::uint32_t>(order.size()), centroids, order, 0);

  std::vector<Triangle> sorted(triangles_.size());
  prepared_.resize(triangles_.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    sorted[i] = triangles_[order[i]];
    prepared_[i] = Prepared{sorted[i].a, sorted[i].b - sorted[i].a, sorted[i].c - sorted[i].a};
  }
  triangles_ = std::move(sorted);
}

std::uint32_t RayCaster::build(std::uint32_t begin, std::uint32_t end,
                               std::vector<Vector3f>& centroids, std::vector<std::uint32_t>& order,
                               int depth) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(Node{});
  Bounds box, centroid_box;
  for (std::uint32_t i = begin; i < end; ++i) {
    box.grow(triangle_bounds(triangles_[order[i]]));
    centroid_box.grow(centroids[order[i]]);
  }
  auto make_leaf = [&] {
    Node& n = nodes_[index];
    for (int k = 0; k < 3; ++k) {
      n.lo[k] = box.lo[k];
      n.hi[k] = box.hi[k];
    }
    n.first = begin;
    n.count = end - begin;
  };
  const std::uint32_t count = end - begin;
  // The depth cap bounds the traversal stack; real scenes stay far below it.
  if (count <= kMaxLeafSize || depth >= kMaxDepth) {
    make_leaf();
    return index;
  }

  // Binned SAH over the axis of the largest centroid extent.
  const Vector3f extent = centroid_box.hi - centroid_box.lo;
  int axis = 0;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  std::uint32_t mid = begin + count / 2;
  if (extent[axis] > 1e-9F) {
    std::array<Bounds, kBins> bin_box;
    std::array<std::uint32_t, kBins> bin_count{};
    const float scale = kBins / extent[axis];
    auto bin_of = [&](std::uint32_t tri) {
      const int b = static_cast<int>((centroids[tri][axis] - centroid_box.lo[axis]) * scale);
      return std::clamp(b, 0, kBins - 1);
    };
    for (std::uint32_t i = begin; i < end; ++i) {
      const int b = bin_of(order[i]);
      ++bin_count[b];
      bin_box[b].grow(triangle_bounds(triangles_[order[i]]));
    }
    std::array<float, kBins> right_cost{};
    Bounds acc;
    std::uint32_t acc_count = 0;
    for (int b = kBins - 1; b > 0; --b) {
      acc.grow(bin_box[b]);
      acc_count += bin_count[b];
      right_cost[b] = acc.area() * static_cast<float>(acc_count);
    }
    acc = Bounds{};
    acc_count = 0;
    float best = std::numeric_limits<float>::max();
    int best_split = -1;
    for (int b = 0; b + 1 < kBins; ++b) {
      acc.grow(bin_box[b]);
      acc_count += bin_count[b];
      const float cost = acc.area() * static_cast<float>(acc_count) + right_cost[b + 1];
      if (acc_count > 0 && acc_count < count && cost < best) {
        best = cost;
        best_split = b;
      }
    }
    if (best_split >= 0) {
      auto* split = std::partition(order.data() + begin, order.data() + end,
                                   [&](std::uint32_t tri) { return bin_of(tri) <= best_split; });
      mid = static_cast<std::uint32_t>(split - order.data());
    } else {
      std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                       [&](auto l, auto r) { return centroids[l][axis] < centroids[r][axis]; });
    }
  }
  const std::uint32_t left = build(begin, mid, centroids, order, depth + 1);
  (void)left;  // always index + 1
  const std::uint32_t right = build(mid, end, centroids, order, depth + 1);
  Node& n = nodes_[index];
  for (int k = 0; k < 3; ++k) {
    n.lo[k] = box.lo[k];
    n.hi[k] = box.hi[k];
  }
  n.first = right;
  n.count = 0;
  return index;
}

bool RayCaster::cast(const Vector3f& origin, const Vector3f& direction, float min_distance_m,
                     float max_distance_m, RayHit& hit) const {
  if (nodes_.empty()) return false;
  const float inf = std::numeric_limits<float>::infinity();
  const float inv[3] = {direction.x() != 0.0F ? 1.0F / direction.x() : inf,
                        direction.y() != 0.0F ? 1.0F / direction.y() : inf,
                        direction.z() != 0.0F ? 1.0F / direction.z() : inf};
  const float o[3] = {origin.x(), origin.y(), origin.z()};
  auto slab = [&](const Node& n, float t_max) {
    float t0 = min_distance_m, t1 = t_max;
    for (int k = 0; k < 3; ++k) {
      float near = (n.lo[k] - o[k]) * inv[k];
      float far = (n.hi[k] - o[k]) * inv[k];
      if (near > far) std::swap(near, far);
      // NaN (0 * inf on a slab face) compares false and leaves the interval unchanged.
      t0 = near > t0 ? near : t0;
      t1 = far < t1 ? far : t1;
    }
    return t0 <= t1 ? t0 : inf;
  };

  float best = max_distance_m;
  std::uint32_t best_triangle = 0;
  bool found = false;
  std::array<std::uint32_t, kMaxDepth + 2> stack;
  int top = 0;
  std::uint32_t current = 0;
  if (slab(nodes_[0], best) == inf) return false;
  while (true) {
    const Node& n = nodes_[current];
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const Prepared& p = prepared_[i];
        const Vector3f pv = direction.cross(p.e2);
        const float det = p.e1.dot(pv);
        if (std::abs(det) < 1e-12F) continue;
        const float inv_det = 1.0F / det;
        const Vector3f tv = origin - p.v0;
        const float u = tv.dot(pv) * inv_det;
        if (u < 0.0F || u > 1.0F) continue;
        const Vector3f qv = tv.cross(p.e1);
        const float v = direction.dot(qv) * inv_det;
        if (v < 0.0F || u + v > 1.0F) continue;
        const float t = p.e2.dot(qv) * inv_det;
        if (t > min_distance_m && t < best) {
          best = t;
          best_triangle = i;
          found = true;
        }
      }
    } else {
      const std::uint32_t left = current + 1;
      const std::uint32_t right = n.first;
      const float t_left = slab(nodes_[left], best);
      const float t_right = slab(nodes_[right], best);
      if (t_left != inf && t_right != inf) {
        const bool left_first = t_left <= t_right;
        stack[top++] = left_first ? right : left;
        current = left_first ? left : right;
        continue;
      }
      if (t_left != inf) {
        current = left;
        continue;
      }
      if (t_right != inf) {
        current = right;
        continue;
      }
    }
    // Pop, skipping subtrees that now lie beyond the best hit.
    bool next = false;
    while (top > 0) {
      const std::uint32_t candidate = stack[--top];
      if (slab(nodes_[candidate], best) != inf) {
        current = candidate;
        next = true;
        break;
      }
    }
    if (!next) break;
  }
  if (!found) return false;
  const Prepared& p = prepared_[best_triangle];
  Vector3f normal = p.e1.cross(p.e2).normalized();
  if (normal.dot(direction) > 0.0F) normal = -normal;
  hit.distance_m = best;
  hit.triangle = best_triangle;
  hit.normal = normal;
  return true;
}

}  // namespace sightline::sim
