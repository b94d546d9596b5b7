# Perception: accumulation, range image, ground removal, labeling, cluster filters, proposals.
sightline_library(sightline_perception
  SOURCES
    pose.cpp
    tum_parser.cpp
    pose_buffer.cpp
    accumulation_window.cpp
    projection.cpp
    row_filler.cpp
    masked_gaussian_smoother.cpp
    normal_estimator.cpp
    ground_remover.cpp
    image_labeler.cpp
    cluster_analyzer.cpp
    proposals.cpp
    frame_pipeline.cpp
    synthetic_tunnel.cpp
  PUBLIC_DEPS Eigen3::Eigen sightline::sightline_velodyne)
