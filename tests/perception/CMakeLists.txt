sightline_test(perception_pose_test
  SOURCES pose_test.cpp
  LIBS sightline::sightline_perception)
sightline_test(perception_image_filters_test
  SOURCES image_filters_test.cpp
  LIBS sightline::sightline_perception)
sightline_test(perception_ground_test
  SOURCES ground_test.cpp
  LIBS sightline::sightline_perception)
sightline_test(perception_labeling_test
  SOURCES labeling_test.cpp
  LIBS sightline::sightline_perception)
sightline_test(perception_pipeline_test
  SOURCES pipeline_test.cpp
  LIBS sightline::sightline_perception)
# Counts allocations by replacing operator new, which sanitizers also replace.
if(NOT SIGHTLINE_SANITIZE)
  sightline_test(perception_allocation_test
    SOURCES allocation_test.cpp
    LIBS sightline::sightline_perception)
endif()
