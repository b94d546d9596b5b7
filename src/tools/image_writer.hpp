#pragma once
// PNG renderings of the perception images (the paper's Figure 3 panels C to G), written with
// libpng. Rows are flipped so that up is up (row 0 of a range image is the lowest elevation).

#include <cstdint>
#include <string>
#include <vector>

#include "sightline/perception/frame_pipeline.hpp"

namespace sightline::tools {

// 8-bit RGB, row-major from the top. Throws std::runtime_error naming the file on failure.
void write_png_rgb(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& rgb);

// Writes DIR/frame_NNNNNN_{range,intensity,normals,labels,clusters}.png.
void write_frame_images(const std::string& folder, const perception::FramePipeline& pipeline,
                        const perception::FrameResult& frame);

}  // namespace sightline::tools
