sightline_test(visca_codec_test SOURCES visca_codec_test.cpp visca_stream_test.cpp
  LIBS sightline::sightline_ptz)
sightline_test(pelco_codec_test SOURCES pelco_codec_test.cpp LIBS sightline::sightline_ptz)
sightline_test(head_model_test SOURCES head_model_test.cpp LIBS sightline::sightline_ptz)
