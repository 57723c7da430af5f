# A project apart from Argus that builds against an installed Argus, as a user's would:
#   cmake -S tests/package/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B
# (tests/package/consumer_test.sh). ARGUS_REQUIRED_VERSION lets the test ask for a version the
# package must refuse.
cmake_minimum_required(VERSION 3.25)
project(argus_consumer LANGUAGES CXX)

set(ARGUS_REQUIRED_VERSION 0.1 CACHE STRING "The Argus version asked of find_package")
find_package(Argus ${ARGUS_REQUIRED_VERSION} CONFIG REQUIRED COMPONENTS core)

add_executable(argus-consumer main.cpp)
target_link_libraries(argus-consumer PRIVATE Argus::core)
# The installed scenarios, from the package's own variable.
target_compile_definitions(argus-consumer PRIVATE ARGUS_SCENARIOS_DIR="${Argus_SCENARIOS_DIR}")

# The DDS seam's headers include the generated wire types: building this shows they installed.
if(Argus_WITH_DDS)
  add_executable(argus-consumer-dds dds_main.cpp)
  target_link_libraries(argus-consumer-dds PRIVATE Argus::dds)
endif()
