sightline_test(velodyne_decoder_test
  SOURCES packet_decoder_test.cpp
  LIBS sightline::sightline_velodyne)
sightline_test(velodyne_stream_test
  SOURCES sensor_stream_test.cpp
  LIBS sightline::sightline_velodyne)
sightline_test(velodyne_position_test
  SOURCES position_packet_test.cpp
  LIBS sightline::sightline_velodyne)
# Counts allocations by replacing operator new, which sanitizers also replace.
if(NOT SIGHTLINE_SANITIZE)
  sightline_test(velodyne_allocation_test
    SOURCES allocation_test.cpp ${SIGHTLINE_ALLOCATION_COUNTER}
    LIBS sightline::sightline_velodyne)
endif()
