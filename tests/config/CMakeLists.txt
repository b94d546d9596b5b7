sightline_test(config_reader_test
  SOURCES config_reader_test.cpp
  LIBS sightline::sightline_config)
