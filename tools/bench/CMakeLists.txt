add_executable(argus-bench-episode episode_bench.cpp)
argus_target_options(argus-bench-episode)
target_link_libraries(argus-bench-episode PRIVATE Argus::core benchmark::benchmark)
target_compile_definitions(argus-bench-episode PRIVATE ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(argus-bench-planning planning_bench.cpp)
argus_target_options(argus-bench-planning)
target_link_libraries(argus-bench-planning PRIVATE Argus::core benchmark::benchmark)
target_compile_definitions(argus-bench-planning PRIVATE ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(argus-bench-agents agents_bench.cpp)
argus_target_options(argus-bench-agents)
target_link_libraries(argus-bench-agents PRIVATE Argus::core benchmark::benchmark)

if(ARGUS_WITH_DDS)
  add_executable(argus-bench-pingpong dds_pingpong.cpp)
  argus_target_options(argus-bench-pingpong)
  target_link_libraries(argus-bench-pingpong PRIVATE Argus::dds CLI11::CLI11)
endif()

add_executable(argus-ftm-compare ftm_compare.cpp)
argus_target_options(argus-ftm-compare)
target_link_libraries(argus-ftm-compare PRIVATE Argus::core CLI11::CLI11 spdlog::spdlog)

add_executable(argus-bench-learn learn_bench.cpp)
argus_target_options(argus-bench-learn)
target_link_libraries(argus-bench-learn PRIVATE Argus::core benchmark::benchmark)
target_compile_definitions(argus-bench-learn PRIVATE ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(argus-bench-best-possible best_possible_bench.cpp)
argus_target_options(argus-bench-best-possible)
target_link_libraries(argus-bench-best-possible PRIVATE Argus::core benchmark::benchmark)
target_compile_definitions(argus-bench-best-possible PRIVATE ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(argus-bench-vision vision_bench.cpp)
argus_target_options(argus-bench-vision)
target_link_libraries(argus-bench-vision PRIVATE Argus::core benchmark::benchmark)
