# Simulated missions and their evaluation: `sightline simulate` and `sightline evaluate`.
# Included from src/tools/CMakeLists.txt.
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(fmt REQUIRED)
sightline_library(sightline_eval
  SOURCES eval_truth.cpp eval_runs.cpp eval_metrics.cpp eval_report.cpp eval_plots.cpp
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS PNG::PNG fmt::fmt)
target_sources(sightline PRIVATE simulate_command.cpp evaluate_command.cpp)
target_link_libraries(sightline PRIVATE sightline::sightline_sim sightline::sightline_eval
                                        nlohmann_json::nlohmann_json)
