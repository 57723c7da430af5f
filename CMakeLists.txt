cmake_minimum_required(VERSION 3.25)
project(argus VERSION 0.1.0 LANGUAGES CXX)

# ccache makes rebuilds on a clean clone cheap; it is optional.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ArgusTarget)
# Where `cmake --install` puts things (docs/design.md, "The installed layout"); set before the
# subdirectories, whose targets install themselves and whose executables find data from them.
include(GNUInstallDirs)
set(ARGUS_INSTALL_SHAREDIR ${CMAKE_INSTALL_DATADIR}/argus)
set(ARGUS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Argus)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The multi-process agents need Fast DDS and its IDL generator (tools/install-deps.sh).
option(ARGUS_WITH_DDS "Build the DDS agents, launcher and their tests" ON)
if(ARGUS_WITH_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps REQUIRED)
  find_program(FASTDDSGEN fastddsgen REQUIRED)
endif()

include(CTest)

if(ARGUS_WITH_DDS)
  add_subdirectory(idl)
endif()
add_subdirectory(common)
if(ARGUS_WITH_DDS)
  add_subdirectory(agents)
endif()
add_subdirectory(tools)
include(ArgusPackage)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
