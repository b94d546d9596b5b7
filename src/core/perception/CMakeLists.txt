# Perception: accumulation, range image, ground removal, labeling, cluster filters, proposals.
sightline_library(sightline_perception
  SOURCES
    pose.cpp
    tum_parser.cpp
    pose_buffer.cpp
    pose_gate.cpp
    deskew_grid.cpp
    accumulation_window.cpp
    projection.cpp
    row_filler.cpp
    masked_gaussian_smoother.cpp
    xyz_planes.cpp
    index_list.cpp
    normal_estimator.cpp
    ground_remover.cpp
    image_labeler.cpp
    cluster_analyzer.cpp
    proposals.cpp
    frame_pipeline.cpp
    tunables.cpp
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/include
  PUBLIC_DEPS Eigen3::Eigen sightline::sightline_velodyne)
# The per-point and per-pixel loops vectorise only if GCC may evaluate sqrt, division and
# float->int conversion unconditionally: no errno from libm (nothing in the core reads errno) and
# no trapping floating point (nothing enables FP exceptions). Results, NaN and infinity handling
# are unchanged: this is not -ffast-math. No contraction into fused multiply-adds either: the
# AVX-512 clones (fast_math.hpp) and aarch64 would otherwise round differently from SSE2.
target_compile_options(sightline_perception PRIVATE -fno-math-errno -fno-trapping-math
                                                    -ffp-contract=off)
# The frame stages run over 216k pixels and ~290k points: unoptimised (Debug, ASan) they make the
# test suite slow, so Debug builds still optimise lightly (debug info and sanitizers unchanged).
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(sightline_perception PRIVATE -O1)
endif()
