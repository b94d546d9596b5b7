#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sightline/perception/fast_math.hpp"
#include "sightline/perception/image_filters.hpp"
#include "sightline/perception/xyz_planes.hpp"

namespace sightline::perception {
namespace {

// Every pixel of one row's interior (not the wrapping columns): straight-line code with selects
// over whole rows (which GCC vectorises), the same operations in the same order as
// estimate_pixel, so the same bits. With all four neighbours (right, up, left, down) usable, one
// product (right - left) x (up - down); else the sum of the products of the usable consecutive
// pairs; each turned toward the sensor, then normalised (zero without any usable pair) and
// written as 3 floats a pixel into the row of the normal image. (Writing them there directly,
// not through x, y, z arrays and a separate interleaving copy, is faster.)
struct RowView {
  const float* x;
  const float* y;
  const float* z;
  const float* range;
};
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void normals_row(RowView centre, RowView up, RowView down,
                                                           float max_jump, int cols,
                                                           float* __restrict out) {
  // (Only the output needs restrict: the inputs are read-only, so they may alias each other.)
  for (int i = 1; i + 1 < cols; ++i) {
    const float r = centre.range[i];
    const float limit = max_jump * r;
    const float cx = centre.x[i];
    const float cy = centre.y[i];
    const float cz = centre.z[i];
    // Neighbour k (0 right, 1 up, 2 left, 3 down): usable, and d = neighbour - centre. An unusable
    // neighbour's d is never used (its products are not selected), so it is not zeroed: zeroing
    // it by a select per coordinate stops GCC from vectorising the loop. Written out: with arrays
    // and loops GCC keeps branches. (0/1 integers and &: a bool && makes branches.)
    const auto usable = [&](float q) {
      return (q > 0.0F ? 1 : 0) & (std::fabs(q - r) <= limit ? 1 : 0);
    };
    const int ok0 = usable(centre.range[i + 1]);
    const int ok1 = usable(up.range[i]);
    const int ok2 = usable(centre.range[i - 1]);
    const int ok3 = usable(down.range[i]);
    const float dx0 = centre.x[i + 1] - cx;
    const float dy0 = centre.y[i + 1] - cy;
    const float dz0 = centre.z[i + 1] - cz;
    const float dx1 = up.x[i] - cx;
    const float dy1 = up.y[i] - cy;
    const float dz1 = up.z[i] - cz;
    const float dx2 = centre.x[i - 1] - cx;
    const float dy2 = centre.y[i - 1] - cy;
    const float dz2 = centre.z[i - 1] - cz;
    const float dx3 = down.x[i] - cx;
    const float dy3 = down.y[i] - cy;
    const float dz3 = down.z[i] - cz;
    // u x v turned toward the sensor (away from the centre's ray).
    const auto turned_cross = [&](float ux, float uy, float uz, float vx, float vy, float vz,
                                  float& mx, float& my, float& mz) {
      mx = uy * vz - uz * vy;
      my = uz * vx - ux * vz;
      mz = ux * vy - uy * vx;
      const int turn = mx * cx + (my * cy + mz * cz) > 0.0F ? 1 : 0;
      mx = turn ? -mx : mx;
      my = turn ? -my : my;
      mz = turn ? -mz : mz;
    };
    // All four: (d_right - d_left) x (d_up - d_down).
    float fx;
    float fy;
    float fz;
    turned_cross(dx0 - dx2, dy0 - dy2, dz0 - dz2, dx1 - dx3, dy1 - dy3, dz1 - dz3, fx, fy, fz);
    // Otherwise: the sum over the usable pairs (k, k + 1), each product turned on its own.
    float px = 0.0F;
    float py = 0.0F;
    float pz = 0.0F;
    const auto add_pair = [&](int pair, float ux, float uy, float uz, float vx, float vy,
                              float vz) {
      float mx;
      float my;
      float mz;
      turned_cross(ux, uy, uz, vx, vy, vz, mx, my, mz);
      px = pair ? px + mx : px;
      py = pair ? py + my : py;
      pz = pair ? pz + mz : pz;
    };
    add_pair(ok0 & ok1, dx0, dy0, dz0, dx1, dy1, dz1);
    add_pair(ok1 & ok2, dx1, dy1, dz1, dx2, dy2, dz2);
    add_pair(ok2 & ok3, dx2, dy2, dz2, dx3, dy3, dz3);
    add_pair(ok3 & ok0, dx3, dy3, dz3, dx0, dy0, dz0);
    const int all = ok0 & ok1 & ok2 & ok3;
    const float sx = all ? fx : px;
    const float sy = all ? fy : py;
    const float sz = all ? fz : pz;
    const float len = std::sqrt(sx * sx + (sy * sy + sz * sz));
    const int use = (r > 0.0F ? 1 : 0) & (len > 0.0F ? 1 : 0);
    const float safe = len > 0.0F ? len : 1.0F;
    out[3 * i] = use ? sx / safe : 0.0F;
    out[3 * i + 1] = use ? sy / safe : 0.0F;
    out[3 * i + 2] = use ? sz / safe : 0.0F;
  }
}

}  // namespace

NormalEstimator::NormalEstimator(const ProjectionOptions& projection, const NormalOptions& options)
    : options_(options),
      rows_xyz_(static_cast<std::size_t>(projection.cols) * 9),
      row_normals_(static_cast<std::size_t>(projection.cols) * 3) {}

void NormalEstimator::estimate(const RangeImage& image,
                               std::vector<Eigen::Vector3f>& normals) const {
  const int rows = image.rows;
  const int cols = image.cols;
  const float max_jump = static_cast<float>(options_.max_range_ratio_jump);
  const float* xyz = image.xyz.data()->data();
  const float* range = image.range.data();
  float* out = normals.data()->data();
  // Scratch: x, y, z of three consecutive image rows (a ring: row r in slot r % 3).
  const std::size_t n = static_cast<std::size_t>(cols);
  const auto slot = [&](int row, int axis) {
    return rows_xyz_.data() + ((row % 3) * 3 + axis) * n;
  };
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
    normals_row(view(row), view(row + 1), view(row - 1), max_jump, cols, out + 3 * n * row);
    estimate_pixel(image, row, 0, normals);  // the wrapping columns
    estimate_pixel(image, row, cols - 1, normals);
  }
}

void NormalEstimator::estimate_at(const RangeImage& image, std::span<const std::int32_t> pixels,
                                  std::vector<Eigen::Vector3f>& normals) const {
  const int rows = image.rows;
  const int cols = image.cols;
  const float max_jump = static_cast<float>(options_.max_range_ratio_jump);
  const float* xyz = image.xyz.data()->data();
  const std::size_t n = static_cast<std::size_t>(cols);
  // The ring of estimate(), remembering which row each slot holds: a run of dense rows loads
  // each row once.
  int loaded[3] = {-1, -1, -1};
  const auto slot = [&](int row, int axis) {
    return rows_xyz_.data() + ((row % 3) * 3 + axis) * n;
  };
  const auto load = [&](int row) {
    if (loaded[row % 3] == row) return;
    deinterleave_xyz(xyz + 3 * n * row, cols, slot(row, 0), slot(row, 1), slot(row, 2));
    loaded[row % 3] = row;
  };
  const auto view = [&](int r) {
    return RowView{slot(r, 0), slot(r, 1), slot(r, 2), image.range.data() + n * r};
  };
  // Alone a pixel costs about 130 instructions, a whole vectorised row about 40 per column
  // (callgrind, AVX2): rows with more listed pixels than a quarter of the columns are done whole.
  const std::size_t dense = std::max<std::size_t>(n / 4, 1);
  std::size_t k = 0;
  while (k < pixels.size()) {
    const int row = pixels[k] / cols;
    const std::int32_t row_end = (row + 1) * cols;
    std::size_t end = k;
    while (end < pixels.size() && pixels[end] < row_end) ++end;
    if (row > 0 && row + 1 < rows && cols >= 3 && end - k >= dense) {
      for (const int r : {row - 1, row, row + 1}) load(r);
      float* row_normals = row_normals_.data();
      normals_row(view(row), view(row + 1), view(row - 1), max_jump, cols, row_normals);
      for (std::size_t j = k; j < end; ++j) {
        const int col = pixels[j] - row * cols;
        if (col == 0 || col + 1 == cols) {
          estimate_pixel(image, row, col, normals);  // the wrapping columns
        } else {
          normals[pixels[j]] = Eigen::Vector3f(row_normals[3 * col], row_normals[3 * col + 1],
                                               row_normals[3 * col + 2]);
        }
      }
    } else {
      for (std::size_t j = k; j < end; ++j)
        estimate_pixel(image, row, pixels[j] - row * cols, normals);
    }
    k = end;
  }
}

namespace {

// u x v into m, turned toward the sensor (away from the centre's ray c): normals_row's
// operations in its order.
void turned_cross(const float* u, const float* v, const float* c, float* m) {
  m[0] = u[1] * v[2] - u[2] * v[1];
  m[1] = u[2] * v[0] - u[0] * v[2];
  m[2] = u[0] * v[1] - u[1] * v[0];
  if (m[0] * c[0] + (m[1] * c[1] + m[2] * c[2]) > 0.0F) {
    m[0] = -m[0];
    m[1] = -m[1];
    m[2] = -m[2];
  }
}

}  // namespace

// Plain float arithmetic in normals_row's order, not Eigen's: its NEON kernels fuse multiplies
// and adds, so on aarch64 the two would differ in the last bit.
void NormalEstimator::estimate_pixel(const RangeImage& image, int row, int col,
                                     std::vector<Eigen::Vector3f>& normals) const {
  const int rows = image.rows;
  const int cols = image.cols;
  const float max_jump = static_cast<float>(options_.max_range_ratio_jump);
  const int p = row * cols + col;
  normals[p].setZero();
  const float r = image.range[p];
  if (r <= 0.0F) return;
  const float* centre = image.xyz[p].data();
  // Neighbours in order right, up, left, down; a missing one has ok = false.
  const int neighbour[4] = {row * cols + (col + 1 == cols ? 0 : col + 1),
                            row + 1 < rows ? p + cols : -1,
                            row * cols + (col == 0 ? cols - 1 : col - 1), row > 0 ? p - cols : -1};
  float d[4][3] = {};
  bool ok[4];
  for (int k = 0; k < 4; ++k) {
    const int q = neighbour[k];
    ok[k] = q >= 0 && image.range[q] > 0.0F && std::fabs(image.range[q] - r) <= max_jump * r;
    if (!ok[k]) continue;
    for (int i = 0; i < 3; ++i) d[k][i] = image.xyz[q][i] - centre[i];
  }
  // Area-weighted mean of the pair normals: the raw cross products (each turned toward the
  // sensor) are summed and normalised once. With all four neighbours (the common case) and
  // no fold, the four pair products sum to cross(right - left, up - down): one product.
  float sum[3] = {0.0F, 0.0F, 0.0F};
  if (ok[0] && ok[1] && ok[2] && ok[3]) {
    const float u[3] = {d[0][0] - d[2][0], d[0][1] - d[2][1], d[0][2] - d[2][2]};
    const float v[3] = {d[1][0] - d[3][0], d[1][1] - d[3][1], d[1][2] - d[3][2]};
    turned_cross(u, v, centre, sum);
  } else {
    for (int k = 0; k < 4; ++k) {
      const int k2 = (k + 1) & 3;
      if (!ok[k] || !ok[k2]) continue;
      float m[3];
      turned_cross(d[k], d[k2], centre, m);
      for (int i = 0; i < 3; ++i) sum[i] += m[i];
    }
  }
  const float len = std::sqrt(sum[0] * sum[0] + (sum[1] * sum[1] + sum[2] * sum[2]));
  if (len > 0.0F) normals[p] = Eigen::Vector3f(sum[0] / len, sum[1] / len, sum[2] / len);
}

}  // namespace sightline::perception
