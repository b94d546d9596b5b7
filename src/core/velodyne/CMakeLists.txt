sightline_library(sightline_velodyne
  SOURCES
    sensor_model.cpp
    packet_decoder.cpp
    scan_assembler.cpp
    sensor_stream.cpp
    position_packet.cpp
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/include)
# As perception's (src/core/perception/CMakeLists.txt): vectorisable maths with no errno and no
# trapping, and no fused multiply-adds, so the decoder's vector clones compute the same bits.
target_compile_options(sightline_velodyne PRIVATE -fno-math-errno -fno-trapping-math
                                                  -ffp-contract=off)
