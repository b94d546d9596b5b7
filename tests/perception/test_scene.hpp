#pragma once
// Small analytic scenes ray-cast through the centre of every pixel of a range image, so a test
// knows exactly which surface each pixel shows.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sightline/perception/cloud.hpp"
#include "sightline/perception/projection.hpp"

namespace sightline::perception::test {

enum class Surface : int { kNone = 0, kPlane = 1, kBox = 100 };  // box k is kBox + k

struct Plane {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  float intensity = 40.0F;
  int id = 1;
};

struct Box {
  Eigen::Vector3d min;
  Eigen::Vector3d max;
  float intensity = 90.0F;
};

struct Scene {
  std::vector<Plane> planes;
  std::vector<Box> boxes;
  double noise_m = 0.0;
  unsigned seed = 1;
};

inline double hit_box(const Box& box, const Eigen::Vector3d& d) {
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (0.0 < box.min[k] || 0.0 > box.max[k]) return t1;
      continue;
    }
    double a = box.min[k] / d[k];
    double b = box.max[k] / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0 > 0.0 ? t0 : std::numeric_limits<double>::infinity();
}

// One ray per pixel centre (sensor at the origin). `truth[i]` names the surface of point i:
// a plane's id, or 100 + box index.
inline Cloud cast(const Scene& scene, const ProjectionOptions& options, std::vector<int>& truth,
                  int row_stride = 1) {
  const Projector projector(options);
  Cloud cloud(static_cast<std::size_t>(options.rows) * options.cols);
  truth.assign(cloud.capacity(), 0);
  std::mt19937 rng(scene.seed);
  std::normal_distribution<double> noise(0.0, scene.noise_m > 0 ? scene.noise_m : 1.0);
  for (int row = 0; row < options.rows; row += row_stride) {
    const double e = projector.elevation_of_row_rad(row);
    for (int col = 0; col < options.cols; ++col) {
      const double a = projector.azimuth_of_col_rad(col);
      const Eigen::Vector3d d(std::cos(e) * std::cos(a), -std::cos(e) * std::sin(a), std::sin(e));
      double best = std::numeric_limits<double>::infinity();
      float intensity = 0.0F;
      int id = 0;
      for (const Plane& p : scene.planes) {
        const double dn = d.dot(p.normal);
        if (std::abs(dn) < 1e-9) continue;
        const double t = p.point.dot(p.normal) / dn;
        if (t > 0 && t < best) {
          best = t;
          intensity = p.intensity;
          id = p.id;
        }
      }
      for (std::size_t b = 0; b < scene.boxes.size(); ++b) {
        const double t = hit_box(scene.boxes[b], d);
        if (t < best) {
          best = t;
          intensity = scene.boxes[b].intensity;
          id = 100 + static_cast<int>(b);
        }
      }
      if (!std::isfinite(best) || best > 60.0) continue;
      const double r = best + (scene.noise_m > 0 ? noise(rng) : 0.0);
      const Eigen::Vector3d x = d * r;
      truth[cloud.size] = id;
      cloud.points[cloud.size++] = CloudPoint{static_cast<float>(x.x()), static_cast<float>(x.y()),
                                              static_cast<float>(x.z()), intensity};
    }
  }
  return cloud;
}

// Surface id per pixel of a projected image (0 where empty).
inline std::vector<int> pixel_truth(const RangeImage& image, const std::vector<int>& truth) {
  std::vector<int> out(image.pixels(), 0);
  for (std::size_t p = 0; p < image.pixels(); ++p) {
    if (image.index[p] >= 0) out[p] = truth[static_cast<std::size_t>(image.index[p])];
  }
  return out;
}

}  // namespace sightline::perception::test
