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
