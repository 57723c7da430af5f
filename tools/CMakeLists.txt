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
