sightline_test(velodyne_decoder_test
  SOURCES packet_decoder_test.cpp
  LIBS sightline::sightline_velodyne)
