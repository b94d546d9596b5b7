#include <Eigen/Geometry>
#include <cmath>
#include <cstring>

#include "sightline/perception/fast_math.hpp"
#include "sightline/perception/image_filters.hpp"
#include "sightline/perception/xyz_planes.hpp"

namespace sightline::perception {
namespace {

// One row of normals from three arrays back to 3 floats a pixel. x86-64's baseline SSE2 cannot
// vectorise the 3-float stride; the AVX2 and AVX-512 clones of this copy and of
// deinterleave_xyz can (2.8 M instructions a frame fewer).
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void interleave(const float* __restrict x,
                                                          const float* __restrict y,
                                                          const float* __restrict z, int first,
                                                          int last, float* __restrict xyz) {
  for (int i = first; i < last; ++i) {
    xyz[3 * i] = x[i];
    xyz[3 * i + 1] = y[i];
    xyz[3 * i + 2] = z[i];
  }
}

// The common case over the interior of one row: a valid pixel whose four neighbours (right, up,
// left, down) are all usable gets (right - left) x (up - down), turned toward the sensor and
// normalised. Straight-line code with selects over whole rows (which GCC vectorises), with the
// same operations in the same order as estimate_pixel, so the same bits. Any other valid pixel
// gets zero and a mark in `rest`, for estimate_pixel.
struct RowView {
  const float* x;
  const float* y;
  const float* z;
  const float* range;
};
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void full_neighbourhood_row(
    RowView centre, RowView up, RowView down, float max_jump, int cols, float* __restrict nx,
    float* __restrict ny, float* __restrict nz, std::uint8_t* __restrict rest) {
  // (Only the outputs need restrict: the inputs are read-only, so they may alias each other.)
  for (int i = 1; i + 1 < cols; ++i) {
    const float r = centre.range[i];
    const float limit = max_jump * r;
    const bool ok = (centre.range[i + 1] > 0.0F) & (std::fabs(centre.range[i + 1] - r) <= limit) &
                    (up.range[i] > 0.0F) & (std::fabs(up.range[i] - r) <= limit) &
                    (centre.range[i - 1] > 0.0F) & (std::fabs(centre.range[i - 1] - r) <= limit) &
                    (down.range[i] > 0.0F) & (std::fabs(down.range[i] - r) <= limit);
    const float cx = centre.x[i];
    const float cy = centre.y[i];
    const float cz = centre.z[i];
    // d_right - d_left and d_up - d_down, each d = neighbour - centre.
    const float ax = (centre.x[i + 1] - cx) - (centre.x[i - 1] - cx);
    const float ay = (centre.y[i + 1] - cy) - (centre.y[i - 1] - cy);
    const float az = (centre.z[i + 1] - cz) - (centre.z[i - 1] - cz);
    const float bx = (up.x[i] - cx) - (down.x[i] - cx);
    const float by = (up.y[i] - cy) - (down.y[i] - cy);
    const float bz = (up.z[i] - cz) - (down.z[i] - cz);
    float sx = ay * bz - az * by;
    float sy = az * bx - ax * bz;
    float sz = ax * by - ay * bx;
    const bool flip = sx * cx + (sy * cy + sz * cz) > 0.0F;
    sx = flip ? -sx : sx;
    sy = flip ? -sy : sy;
    sz = flip ? -sz : sz;
    const float len = std::sqrt(sx * sx + (sy * sy + sz * sz));
    const bool use = ok & (r > 0.0F) & (len > 0.0F);
    const float safe = len > 0.0F ? len : 1.0F;
    nx[i] = use ? sx / safe : 0.0F;
    ny[i] = use ? sy / safe : 0.0F;
    nz[i] = use ? sz / safe : 0.0F;
    rest[i] = (r > 0.0F) & !ok;
  }
}

}  // namespace

NormalEstimator::NormalEstimator(const ProjectionOptions& projection, const NormalOptions& options)
    : options_(options),
      rows_xyz_(static_cast<std::size_t>(projection.cols) * 12),
      rest_(static_cast<std::size_t>(projection.cols), 0) {}

void NormalEstimator::estimate(const RangeImage& image,
                               std::vector<Eigen::Vector3f>& normals) const {
  const int rows = image.rows;
  const int cols = image.cols;
  const float max_jump = static_cast<float>(options_.max_range_ratio_jump);
  const float* xyz = image.xyz.data()->data();
  const float* range = image.range.data();
  float* out = normals.data()->data();
  // Scratch: x, y, z of three consecutive image rows (a ring: row r in slot r % 3), then the
  // output row's x, y, z.
  const std::size_t n = static_cast<std::size_t>(cols);
  const auto slot = [&](int row, int axis) {
    return rows_xyz_.data() + ((row % 3) * 3 + axis) * n;
  };
  float* nx = rows_xyz_.data() + 9 * n;
  float* ny = nx + n;
  float* nz = ny + n;
  const auto load = [&](int row) {
    deinterleave_xyz(xyz + 3 * n * row, cols, slot(row, 0), slot(row, 1), slot(row, 2));
  };
  if (rows >= 3 && cols >= 3) {
    load(0);
    load(1);
  }
  for (int row = 0; row < rows; ++row) {
    if (row == 0 || row + 1 == rows || cols < 3) {
      for (int col = 0; col < cols; ++col) estimate_pixel(image, row, col, normals);
      continue;
    }
    load(row + 1);
    const auto view = [&](int r) {
      return RowView{slot(r, 0), slot(r, 1), slot(r, 2), range + n * r};
    };
    full_neighbourhood_row(view(row), view(row + 1), view(row - 1), max_jump, cols, nx, ny, nz,
                           rest_.data());
    interleave(nx, ny, nz, 1, cols - 1, out + 3 * n * row);
    estimate_pixel(image, row, 0, normals);  // the wrapping columns
    estimate_pixel(image, row, cols - 1, normals);
    // Most of a row needs nothing more: skip eight zero marks at a time.
    for (int col = 1; col + 1 < cols;) {
      std::uint64_t eight = 0;
      if (col + 8 < cols) std::memcpy(&eight, rest_.data() + col, sizeof eight);
      if (col + 8 < cols && eight == 0) {
        col += 8;
        continue;
      }
      if (rest_[col]) estimate_pixel(image, row, col, normals);
      ++col;
    }
  }
}

void NormalEstimator::estimate_pixel(const RangeImage& image, int row, int col,
                                     std::vector<Eigen::Vector3f>& normals) const {
  const int rows = image.rows;
  const int cols = image.cols;
  const float max_jump = static_cast<float>(options_.max_range_ratio_jump);
  const int p = row * cols + col;
  normals[p].setZero();
  const float r = image.range[p];
  if (r <= 0.0F) return;
  const Eigen::Vector3f& centre = image.xyz[p];
  // Neighbours in order right, up, left, down; a missing one has ok = false.
  const int neighbour[4] = {row * cols + (col + 1 == cols ? 0 : col + 1),
                            row + 1 < rows ? p + cols : -1,
                            row * cols + (col == 0 ? cols - 1 : col - 1), row > 0 ? p - cols : -1};
  Eigen::Vector3f d[4] = {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(),
                          Eigen::Vector3f::Zero()};
  bool ok[4];
  for (int k = 0; k < 4; ++k) {
    const int q = neighbour[k];
    ok[k] = q >= 0 && image.range[q] > 0.0F && std::fabs(image.range[q] - r) <= max_jump * r;
    if (ok[k]) d[k] = image.xyz[q] - centre;
  }
  // Area-weighted mean of the pair normals: the raw cross products (each turned toward the
  // sensor) are summed and normalised once. With all four neighbours (the common case) and
  // no fold, the four pair products sum to cross(right - left, up - down): one product.
  Eigen::Vector3f sum;
  if (ok[0] && ok[1] && ok[2] && ok[3]) {
    sum = (d[0] - d[2]).cross(d[1] - d[3]);
    if (sum.dot(centre) > 0.0F) sum = -sum;
  } else {
    sum.setZero();
    for (int k = 0; k < 4; ++k) {
      const int k2 = (k + 1) & 3;
      if (!ok[k] || !ok[k2]) continue;
      const Eigen::Vector3f n = d[k].cross(d[k2]);
      sum += n.dot(centre) > 0.0F ? -n : n;
    }
  }
  const float len = sum.norm();
  if (len > 0.0F) normals[p] = sum / len;
}

}  // namespace sightline::perception
