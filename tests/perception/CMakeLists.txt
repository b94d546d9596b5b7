sightline_test(perception_pose_test
  SOURCES pose_test.cpp
  LIBS sightline::sightline_perception)
sightline_test(perception_image_filters_test
  SOURCES image_filters_test.cpp
  LIBS sightline::sightline_perception)
sightline_test(perception_ground_test
  SOURCES ground_test.cpp
  LIBS sightline::sightline_perception sightline::sightline_sim)
sightline_test(perception_labeling_test
  SOURCES labeling_test.cpp
  LIBS sightline::sightline_perception)
sightline_test(perception_pipeline_test
  SOURCES pipeline_test.cpp
  LIBS sightline::sightline_perception sightline::sightline_sim)
sightline_test(perception_retune_test
  SOURCES retune_test.cpp
  LIBS sightline::sightline_perception sightline::sightline_sim)
sightline_test(perception_index_list_test
  SOURCES index_list_test.cpp
  LIBS sightline::sightline_perception)
sightline_test(perception_cluster_filters_test
  SOURCES cluster_filters_test.cpp
  LIBS sightline::sightline_perception)
# Counts allocations by replacing operator new, which sanitizers also replace.
if(NOT SIGHTLINE_SANITIZE)
  sightline_test(perception_allocation_test
    SOURCES allocation_test.cpp ${SIGHTLINE_ALLOCATION_COUNTER}
    LIBS sightline::sightline_perception sightline::sightline_sim)
endif()
if(NOT SIGHTLINE_CORE_ONLY)
  sightline_test(perception_config_test
    SOURCES perception_config_test.cpp
    LIBS sightline::sightline_config sightline::sightline_perception sightline::sightline_sim)
endif()
# Through the real binary: simulate, replay, match against the truth.
if(NOT SIGHTLINE_CORE_ONLY AND TARGET sightline)
  find_package(nlohmann_json 3 REQUIRED)
  sightline_test(perception_replay_e2e_test
    SOURCES replay_e2e_test.cpp
    LIBS nlohmann_json::nlohmann_json)
  add_dependencies(perception_replay_e2e_test sightline)
endif()
sightline_test(perception_pose_gate_test
  SOURCES pose_gate_test.cpp
  LIBS sightline::sightline_perception)
sightline_test(perception_deskew_grid_test
  SOURCES deskew_grid_test.cpp
  LIBS sightline::sightline_perception)
