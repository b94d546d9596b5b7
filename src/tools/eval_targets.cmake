# Simulated missions and their evaluation: `sightline simulate` and `sightline evaluate`.
# Included from src/tools/CMakeLists.txt.
find_package(nlohmann_json 3 REQUIRED)
target_sources(sightline PRIVATE simulate_command.cpp)
target_link_libraries(sightline PRIVATE sightline::sightline_sim nlohmann_json::nlohmann_json)
