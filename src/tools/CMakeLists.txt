# The `sightline` command. Never linked into the daemon's real-time path.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

add_executable(sightline
  main.cpp
  sensor_options.cpp
  point_writer.cpp
  info_command.cpp
  decode_command.cpp
  bench_command.cpp)
target_link_libraries(sightline PRIVATE
  sightline::sightline_velodyne
  sightline::sightline_config
  sightline::sightline_pcap
  CLI11::CLI11
  fmt::fmt)
sightline_target_defaults(sightline)
install(TARGETS sightline RUNTIME DESTINATION bin)

# The simulated PTZ head behind a pty: `sightline ptz-sim` and the serial integration tests.
find_package(Threads REQUIRED)
sightline_library(sightline_ptz_sim
  SOURCES ptz_sim_head.cpp ptz_sim_pty.cpp
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC_DEPS sightline::sightline_ptz Threads::Threads)
target_sources(sightline PRIVATE ptz_sim_command.cpp)
target_link_libraries(sightline PRIVATE sightline::sightline_ptz_sim sightline::sightline_head_config)
include(eval_targets.cmake)
include(perception_targets.cmake)

# `sightline top`: live view of sightlined's StatsD metrics.
target_sources(sightline PRIVATE top_command.cpp)
target_link_libraries(sightline PRIVATE sightline::sightline_daemon_runtime)
