# The mission simulator: scenes, ray casting, a walking robot and a VLP-16 packet encoder.
# Pure (Eigen + std + the VLP-16 layout of sightline_velodyne): no I/O.
sightline_library(sightline_sim
  SOURCES
    mesh.cpp
    ray_caster.cpp
    tube.cpp
    artifacts.cpp
    scene.cpp
    scene_tunnel.cpp
    scene_urban.cpp
    trajectory.cpp
    vlp16_encoder.cpp
    lidar_simulator.cpp
  PUBLIC_DEPS sightline::sightline_velodyne Eigen3::Eigen)
# Ray casting tens of millions of rays through unoptimised Eigen makes Debug/ASan runs crawl;
# -O1 (what the AddressSanitizer documentation recommends) keeps every check and is 10x faster.
target_compile_options(sightline_sim PRIVATE $<$<CONFIG:Debug>:-O1>)
