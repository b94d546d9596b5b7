sightline_test(config_reader_test
  SOURCES config_reader_test.cpp
  LIBS sightline::sightline_config)
sightline_test(daemon_head_config_test
  SOURCES daemon_head_config_test.cpp
  LIBS sightline::sightline_config)
sightline_test(daemon_config_test
  SOURCES daemon_config_test.cpp
  LIBS sightline::sightline_config)
