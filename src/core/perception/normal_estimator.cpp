#include <Eigen/Geometry>
#include <cmath>

#include "sightline/perception/image_filters.hpp"

namespace sightline::perception {

NormalEstimator::NormalEstimator(const ProjectionOptions& /*projection*/,
                                 const NormalOptions& options)
    : options_(options) {}

void NormalEstimator::estimate(const RangeImage& image,
                               std::vector<Eigen::Vector3f>& normals) const {
  const int rows = image.rows;
  const int cols = image.cols;
  const float max_jump = static_cast<float>(options_.max_range_ratio_jump);
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      const int p = row * cols + col;
      normals[p].setZero();
      const float r = image.range[p];
      if (r <= 0.0F) continue;
      const Eigen::Vector3f& centre = image.xyz[p];
      // Neighbours in order right, up, left, down; a missing one has ok = false.
      const int neighbour[4] = {
          row * cols + (col + 1 == cols ? 0 : col + 1), row + 1 < rows ? p + cols : -1,
          row * cols + (col == 0 ? cols - 1 : col - 1), row > 0 ? p - cols : -1};
      Eigen::Vector3f d[4] = {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(),
                              Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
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
  }
}

}  // namespace sightline::perception
