#include "image_writer.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace sightline::tools {
namespace {

using perception::RangeImage;

struct Rgb {
  std::uint8_t r, g, b;
};

// A perceptually ordered ramp (dark blue -> cyan -> yellow -> red) for range.
Rgb ramp(double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double r = std::clamp(1.5 - std::abs(4.0 * u - 3.0), 0.0, 1.0);
  const double g = std::clamp(1.5 - std::abs(4.0 * u - 2.0), 0.0, 1.0);
  const double b = std::clamp(1.5 - std::abs(4.0 * u - 1.0), 0.0, 1.0);
  return {static_cast<std::uint8_t>(255 * r), static_cast<std::uint8_t>(255 * g),
          static_cast<std::uint8_t>(255 * b)};
}

// Distinct, stable colours for cluster ids (golden-ratio hue walk).
Rgb id_colour(std::int32_t id) {
  const double h = std::fmod(id * 0.61803398875, 1.0) * 6.0;
  const double x = 1.0 - std::abs(std::fmod(h, 2.0) - 1.0);
  double r = 0, g = 0, b = 0;
  if (h < 1)
    r = 1, g = x;
  else if (h < 2)
    r = x, g = 1;
  else if (h < 3)
    g = 1, b = x;
  else if (h < 4)
    g = x, b = 1;
  else if (h < 5)
    r = x, b = 1;
  else
    r = 1, b = x;
  return {static_cast<std::uint8_t>(60 + 195 * r), static_cast<std::uint8_t>(60 + 195 * g),
          static_cast<std::uint8_t>(60 + 195 * b)};
}

template <class PixelColour>
void render(const std::string& path, const RangeImage& image, PixelColour&& colour) {
  std::vector<std::uint8_t> rgb(image.pixels() * 3);
  for (int row = 0; row < image.rows; ++row) {
    const int out_row = image.rows - 1 - row;  // up is up
    for (int col = 0; col < image.cols; ++col) {
      const Rgb c = colour(image.at(row, col));
      std::uint8_t* o = &rgb[(static_cast<std::size_t>(out_row) * image.cols + col) * 3];
      o[0] = c.r;
      o[1] = c.g;
      o[2] = c.b;
    }
  }
  write_png_rgb(path, image.cols, image.rows, rgb);
}

}  // namespace

void write_png_rgb(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& rgb) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot create the PNG file");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error(path + ": libpng could not start");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": libpng failed while writing");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(&rgb[static_cast<std::size_t>(y) * width * 3]));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

void write_frame_images(const std::string& folder, const perception::FramePipeline& pipeline,
                        const perception::FrameResult& frame) {
  namespace label = perception::label;
  const RangeImage& image = pipeline.image();
  char stem[64];
  std::snprintf(stem, sizeof stem, "/frame_%06llu_", static_cast<unsigned long long>(frame.frame));
  const std::string base = folder + stem;
  constexpr Rgb kEmpty{0, 0, 0};
  const double max_range = 20.0;  // colour scale: 0..20 m, farther saturates

  render(base + "range.png", image, [&](int p) {
    return image.valid(p) ? ramp(std::sqrt(image.range[p] / max_range)) : kEmpty;
  });
  render(base + "intensity.png", image, [&](int p) {
    const auto v = static_cast<std::uint8_t>(std::clamp(image.intensity[p] * 2.0F, 0.0F, 255.0F));
    return image.valid(p) ? Rgb{v, v, v} : kEmpty;
  });
  // The frame estimates normals only inside clusters; the picture shows the whole image's.
  std::vector<Eigen::Vector3f> normals(image.pixels());
  perception::NormalEstimator(pipeline.options().projection, pipeline.options().normals)
      .estimate(image, normals);
  render(base + "normals.png", image, [&](int p) {
    const Eigen::Vector3f& n = normals[p];
    if (n.squaredNorm() == 0.0F) return kEmpty;
    return Rgb{static_cast<std::uint8_t>(127.5F * (n.x() + 1.0F)),
               static_cast<std::uint8_t>(127.5F * (n.y() + 1.0F)),
               static_cast<std::uint8_t>(127.5F * (n.z() + 1.0F))};
  });
  const auto& labels = pipeline.labels();
  render(base + "labels.png", image, [&](int p) {
    const std::int32_t l = labels[p];
    if (l > 0) return id_colour(l);
    if (l == label::kGround) return Rgb{90, 60, 30};      // brown
    if (l == label::kBackground) return Rgb{45, 45, 60};  // dim blue-grey
    if (l == label::kSpeckle || l == label::kOverflow) return Rgb{90, 90, 90};
    return kEmpty;
  });
  render(base + "clusters.png", image, [&](int p) {
    const std::int32_t l = labels[p];
    if (l > 0 && frame.clusters[static_cast<std::size_t>(l - 1)].passed) return id_colour(l);
    if (l > 0) return Rgb{70, 70, 70};  // rejected by a filter
    return image.valid(p) ? Rgb{20, 20, 20} : kEmpty;
  });
}

}  // namespace sightline::tools
