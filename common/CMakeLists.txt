# argus_core: every algorithm of Argus, testable without any middleware.
add_library(argus_core
  src/core/types.cpp
  src/core/version.cpp
  src/app/cluster_topology.cpp
  src/models/sensor_model.cpp
  src/models/proximity_sensor.cpp
  src/models/camera.cpp
  src/models/laser_scanner.cpp
  src/models/registry.cpp
  src/visibility/matrix_norm.cpp
  src/visibility/fusion.cpp
  src/occlusion/obstacle.cpp
  src/kinematics/rail.cpp
  src/world/trajectory.cpp
  src/tracker/chi_square.cpp
  src/tracker/kalman.cpp
  src/tracker/interacting.cpp
  src/dispatch/sensor_cell.cpp
  src/dispatch/pose_search.cpp
  src/dispatch/joint_positioning.cpp
  src/dispatch/normalized_visibility.cpp
  src/dispatch/dispatcher.cpp
  src/dispatch/sensor_search.cpp
  src/dispatch/referee.cpp
  src/dispatch/combination_search.cpp
  src/dispatch/judge.cpp
  src/dispatch/multi_agent_dispatcher.cpp
  src/dispatch/rule_registry.cpp
  src/core/yaml_field.cpp
  src/core/generated_section.cpp
  src/scenario/scenario.cpp
  src/scenario/schema.cpp
  src/scenario/reading.cpp
  src/scenario/read_geometry.cpp
  src/scenario/read_estimation.cpp
  src/scenario/read_dispatch.cpp
  src/scenario/read_sensors.cpp
  src/scenario/read_systems.cpp
  src/core/random.cpp
  src/roles/records.cpp
  src/sim/episode.cpp
  src/sim/output.cpp
  src/sim/round_timing.cpp
  src/roles/roles.cpp
  src/roles/bakhtari2008_roles.cpp
  src/roles/fusion_role.cpp
  src/roles/positioning_role.cpp
  src/roles/cell_simulation.cpp
  src/roles/round_scheduler.cpp
  src/roles/run_record.cpp
  src/roles/round_monitor.cpp
  src/study/optimality_gap.cpp
  src/study/judge_at_size.cpp
  src/study/tracker_consistency.cpp
  src/study/aim_ceiling.cpp
  src/optimize/flexible_tolerance.cpp
  src/optimize/initial_configuration.cpp
  src/fusion/optimal_region.cpp
  src/fusion/measurement.cpp
  src/fusion/fuse.cpp
  src/learn/network.cpp
  src/learn/sarsa.cpp
  src/learn/encoding.cpp
  src/learn/policy.cpp
  src/sim/training.cpp
  src/dispatch/learned_dispatcher.cpp
  src/dispatch/dispatcher_registry.cpp
  src/vision/pinhole.cpp
  src/vision/marker_image.cpp
  src/vision/pixel_noise.cpp
  src/vision/calibration.cpp
  src/vision/camera_view.cpp
  src/view/cell_view.cpp
  src/record/mcap_writer.cpp
  src/record/mcap_reader.cpp
)
add_library(Argus::core ALIAS argus_core)
argus_target_options(argus_core)
# The build's git commit, for --version and the files Argus writes: refreshed at every build.
set(ARGUS_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(argus_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${ARGUS_GENERATED_DIR}/argus_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/argus_commit.cmake
  BYPRODUCTS ${ARGUS_GENERATED_DIR}/argus_commit.hpp
  COMMENT "Argus commit")
add_dependencies(argus_core argus_commit)
set_source_files_properties(src/core/version.cpp PROPERTIES
  COMPILE_DEFINITIONS "ARGUS_VERSION=\"${PROJECT_VERSION}\""
  INCLUDE_DIRECTORIES ${ARGUS_GENERATED_DIR})
target_include_directories(argus_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# OpenCV: bakhtari2008's cameras measuring the marker from images (common/vision), which the world
# runs for `measurement: image`.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
target_include_directories(argus_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(argus_core
  PUBLIC Eigen3::Eigen yaml-cpp ${OpenCV_LIBS}
  PRIVATE nlohmann_json::nlohmann_json)

# argus_dds: the DDS seam. Converts between library messages and the IDL types, owns each
# agent's DDS entities, and runs each agent's loop over its topics (one file per agent).
if(ARGUS_WITH_DDS)
  # The IDL's text, for the omgidl schemas of argus-record's MCAP files (wire_idl_text()).
  set(ARGUS_IDL_FILE ${PROJECT_SOURCE_DIR}/idl/argus.idl)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARGUS_IDL_FILE})
  file(READ ${ARGUS_IDL_FILE} ARGUS_IDL_TEXT)
  configure_file(src/dds/wire_idl.cpp.in ${ARGUS_GENERATED_DIR}/wire_idl.cpp @ONLY)
  add_library(argus_dds
    src/dds/contract.cpp
    src/dds/convert.cpp
    src/dds/node.cpp
    src/dds/loop_support.cpp
    src/dds/world.cpp
    src/dds/view_source.cpp
    src/dds/view_intake.cpp
    src/dds/recording_view_source.cpp
    src/dds/tracker.cpp
    src/dds/coordinator.cpp
    src/dds/sensor.cpp
    src/dds/referee.cpp
    src/dds/judge.cpp
    src/dds/fusion.cpp
    src/dds/security.cpp
    src/dds/raw.cpp
    src/dds/recorder.cpp
    src/dds/replayer.cpp
    ${ARGUS_GENERATED_DIR}/wire_idl.cpp
  )
  add_library(Argus::dds ALIAS argus_dds)
  argus_target_options(argus_dds)
  target_link_libraries(argus_dds PUBLIC argus_core Argus::msgs spdlog::spdlog PRIVATE nlohmann_json::nlohmann_json)
endif()

# Installed as static archives with their headers, exported as Argus::core and Argus::dds
# (cmake/ArgusPackage.cmake). Static, so that the installed executables need no RPATH and a
# consumer's program runs without LD_LIBRARY_PATH; the version and commit are compiled into
# argus_core (src/core/version.cpp), so argus::version_line() holds in the installed layout.
set_target_properties(argus_core PROPERTIES EXPORT_NAME core)
install(TARGETS argus_core EXPORT ArgusTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(ARGUS_HEADER_EXCLUDES)
if(ARGUS_WITH_DDS)
  set_target_properties(argus_dds PROPERTIES EXPORT_NAME dds)
  install(TARGETS argus_dds EXPORT ArgusTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
else()
  set(ARGUS_HEADER_EXCLUDES PATTERN dds EXCLUDE)  # their library is not built
endif()
install(DIRECTORY include/argus DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${ARGUS_HEADER_EXCLUDES})

