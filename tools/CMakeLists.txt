add_executable(argus-sim sim/main.cpp)
argus_target_options(argus-sim)
target_link_libraries(argus-sim PRIVATE Argus::core CLI11::CLI11 spdlog::spdlog)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()

add_executable(argus-oracle-gap oracle/main.cpp)
argus_target_options(argus-oracle-gap)
target_link_libraries(argus-oracle-gap PRIVATE Argus::core CLI11::CLI11 spdlog::spdlog)

if(ARGUS_WITH_DDS)
  add_executable(argus-launch launch/main.cpp launch/process_group.cpp)
  argus_target_options(argus-launch)
  target_link_libraries(argus-launch PRIVATE Argus::core CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
endif()
