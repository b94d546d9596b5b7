#include "sightline/perception/image_labeler.hpp"

#include <cmath>

namespace sightline::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

float ratio_threshold(double alpha_rad, double beta_min_rad) {
  const double t = std::tan(beta_min_rad);
  return static_cast<float>(t / (std::sin(alpha_rad) + t * std::cos(alpha_rad)));
}

}  // namespace

ImageLabeler::ImageLabeler(const ProjectionOptions& projection, const LabelOptions& options)
    : options_(options),
      component_(static_cast<std::size_t>(projection.rows) * projection.cols),
      seed_cols_(options.max_clusters) {
  retune(projection, options);
}

void ImageLabeler::retune(const ProjectionOptions& projection, const LabelOptions& options) {
  options_ = options;
  const double beta = options.beta_min_deg * kPi / 180.0;
  const double row_alpha =
      (projection.elevation_max_deg - projection.elevation_min_deg) * kPi / 180.0 / projection.rows;
  const double col_alpha = 2.0 * kPi / projection.cols;
  row_ratio_ = ratio_threshold(row_alpha, beta);
  col_ratio_ = ratio_threshold(col_alpha, beta);
}

LabelCounters ImageLabeler::label(const RangeImage& image, std::vector<std::int32_t>& labels) {
  LabelCounters counters;
  const int rows = image.rows;
  const int cols = image.cols;
  const bool use_intensity = options_.mode != SegmentationMode::kDepth;
  const float i_min = static_cast<float>(options_.intensity_min);
  const float i_jump = static_cast<float>(options_.intensity_jump);
  const std::int32_t capacity = static_cast<std::int32_t>(options_.max_clusters);
  std::int32_t next_id = 1;
  const float* range = image.range.data();
  const float* intensity = image.intensity.data();
  std::int32_t* out = labels.data();
  std::int32_t* comp = component_.data();

  for (int seed = 0; seed < rows * cols; ++seed) {
    if (out[seed] != label::kNone) continue;
    if (use_intensity && !(intensity[seed] > i_min)) {
      out[seed] = label::kBackground;
      ++counters.background;
      continue;
    }
    const std::int32_t id = next_id <= capacity ? next_id : label::kOverflow;
    out[seed] = id;
    // The component array doubles as the BFS queue: each pixel enters once, as (row << 16 | col)
    // (a pixel index would need a division per pixel to find its row, on the BFS's critical
    // path; docs/benchmarks.md, "Session 5"). The config caps rows at 2048 and cols at 8192.
    std::size_t head = 0;
    std::size_t tail = 0;
    comp[tail++] = (seed / cols) << 16 | (seed % cols);
    while (head < tail) {
      const int row = comp[head] >> 16;
      const int col = comp[head] & 0xFFFF;
      ++head;
      const int p = row * cols + col;
      const float rp = range[p];
      const float ip = intensity[p];
      const int neighbour[4] = {
          row * cols + (col + 1 == cols ? 0 : col + 1), row + 1 < rows ? p + cols : -1,
          row * cols + (col == 0 ? cols - 1 : col - 1), row > 0 ? p - cols : -1};
      for (int k = 0; k < 4; ++k) {
        const int q = neighbour[k];
        if (q < 0 || out[q] != label::kNone) continue;
        const float rq = range[q];
        const float d1 = rp > rq ? rp : rq;
        const float d2 = rp > rq ? rq : rp;
        const float ratio = (k & 1) ? row_ratio_ : col_ratio_;
        if (!(d2 > ratio * d1)) continue;  // beta <= beta_min: an edge between objects
        if (use_intensity) {
          if (!(intensity[q] > i_min)) {
            out[q] = label::kBackground;
            ++counters.background;
            continue;
          }
          if (!(std::fabs(intensity[q] - ip) < i_jump)) continue;
        }
        out[q] = id;
        const int q_row = (k & 1) ? (k == 1 ? row + 1 : row - 1) : row;
        const int q_col = (k & 1) ? col : q - row * cols;
        comp[tail++] = q_row << 16 | q_col;
      }
    }
    if (tail < options_.min_cluster_points) {
      for (std::size_t i = 0; i < tail; ++i) {
        out[(comp[i] >> 16) * cols + (comp[i] & 0xFFFF)] = label::kSpeckle;
      }
      ++counters.speckles;
    } else if (id == label::kOverflow) {
      ++counters.overflowed;
    } else {
      seed_cols_[id - 1] = seed % cols;
      ++counters.clusters;
      ++next_id;
    }
  }
  return counters;
}

}  // namespace sightline::perception
