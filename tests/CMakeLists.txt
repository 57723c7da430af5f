find_package(GTest REQUIRED)
include(GoogleTest)

# Every test carries one label (tools/ci/check-labels.sh fails the gate on a test without one):
#   unit         in-process GoogleTest suites that start no other process (`ctest -L unit`; the
#                ASan+UBSan build runs these);
#   integration  tests that start processes: the executables' command lines, the DDS agents.
# One test executable per room of common/, mirroring its tree. argus-unit-tests builds them all
# and nothing else (the sanitizer builds, tools/ci/sanitizers.sh).
add_custom_target(argus-unit-tests)
function(argus_test name)
  add_executable(${name} ${ARGN})
  add_dependencies(argus-unit-tests ${name})
  argus_target_options(${name})
  target_link_libraries(${name} PRIVATE Argus::core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
endfunction()

# A test that starts processes: add_test(NAME name COMMAND ...) labelled integration, with its
# name in ARGUS_TEST_NAME, from which tests/integration/lib.sh's claim_domain starts its search
# for a DDS domain of the test's own (no test is given a domain by hand).
function(argus_process_test name)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS integration ENVIRONMENT ARGUS_TEST_NAME=${name})
endfunction()

argus_test(models_test models/proximity_sensor_test.cpp models/camera_test.cpp models/laser_scanner_test.cpp
           models/variance_floor_test.cpp models/sensor_model_contract_test.cpp)
argus_test(visibility_test visibility/fusion_test.cpp)
argus_test(occlusion_test occlusion/obstacle_test.cpp)
argus_test(kinematics_test kinematics/rail_test.cpp)
argus_test(world_test world/trajectory_test.cpp)
argus_test(tracker_test tracker/kalman_test.cpp tracker/chi_square_test.cpp tracker/interacting_test.cpp)
argus_test(dispatch_test dispatch/pose_search_test.cpp dispatch/normalized_visibility_test.cpp
           dispatch/dispatcher_test.cpp dispatch/sensor_search_test.cpp dispatch/referee_test.cpp
           dispatch/judge_test.cpp dispatch/multi_agent_dispatcher_test.cpp dispatch/registry_test.cpp
           dispatch/rule_contract_test.cpp dispatch/tie_break_test.cpp dispatch/test_cell.cpp)
argus_test(scenario_test scenario/scenario_test.cpp scenario/schema_test.cpp)
# docs/scenarios.md's key table is the scenario schema's (argus-schema prints it).
argus_process_test(scenario_docs $<TARGET_FILE:argus-schema> --check ${PROJECT_SOURCE_DIR}/docs/scenarios.md)
argus_test(sim_test sim/episode_test.cpp sim/round_timing_test.cpp sim/output_test.cpp)
argus_test(learn_test learn/learn_test.cpp)
argus_test(fusion_test fusion/optimal_region_test.cpp fusion/fuse_test.cpp fusion/measurement_test.cpp)

argus_process_test(argus_sim_cli bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/argus_sim_cli_test.sh
                 $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR})
# Every executable's command line: --version, --help, exit status 2 on a bad one.
set(ARGUS_EXECUTABLES argus-sim argus-optimize argus-train argus-tracker-check argus-calibrate argus-oracle-gap
    argus-ftm-compare)
if(TARGET argus-report)
  list(APPEND ARGUS_EXECUTABLES argus-report)
endif()
if(ARGUS_WITH_DDS)
  list(APPEND ARGUS_EXECUTABLES argus-launch argus-contract argus-view argus-record argus-replay argus-bench-pingpong argus-world argus-tracker
       argus-coordinator argus-sensor argus-referee argus-judge argus-fusion)
endif()
set(ARGUS_EXECUTABLE_FILES)
foreach(exe IN LISTS ARGUS_EXECUTABLES)
  list(APPEND ARGUS_EXECUTABLE_FILES $<TARGET_FILE:${exe}>)
endforeach()
argus_process_test(cli_contract bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_contract_test.sh
                 $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR} ${ARGUS_EXECUTABLE_FILES})
argus_test(study_test study/optimality_gap_test.cpp study/aim_ceiling_test.cpp)
argus_test(roles_test roles/roles_test.cpp roles/tracker_feedback_test.cpp roles/positioning_role_test.cpp roles/round_monitor_test.cpp roles/round_scheduler_test.cpp roles/cell_simulation_test.cpp
           roles/run_record_test.cpp)
argus_test(vision_test vision/marker_image_test.cpp vision/calibration_test.cpp)
argus_test(view_test view/cell_view_test.cpp)
target_link_libraries(view_test PRIVATE nlohmann_json::nlohmann_json)
argus_test(record_test record/mcap_test.cpp)
if(ARGUS_WITH_DDS)
  # argus-view --play's source: a recording written with the library's MCAP writer, played into the view.
  argus_test(view_play_test view/recording_view_source_test.cpp)
  target_link_libraries(view_play_test PRIVATE Argus::dds nlohmann_json::nlohmann_json)
endif()

# Multi-process tests on loopback. Each claims a DDS domain of its own (lib.sh's claim_domain)
# so that they can run in parallel, beside other runs of the suite on the same machine.
if(ARGUS_WITH_DDS)
  foreach(scenario naish2001-straight naish2001-parabolic bakhtari2008-sim cell16-straight laser-straight)
    argus_process_test(launch_equivalence_${scenario}
                       bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/launch_equivalence_test.sh
                       $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim>
                       ${PROJECT_SOURCE_DIR}/deploy/scenarios/${scenario}.yaml)
    set_tests_properties(launch_equivalence_${scenario} PROPERTIES TIMEOUT 900)
  endforeach()
  # Record a lockstep run, read it with an independent MCAP reader (npm's @mcap/core, from
  # tools/install-deps.sh), replay it into a live argus-world: the same files (docs/recording.md).
  argus_process_test(record_replay bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/record_replay_test.sh
                     $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-world> $<TARGET_FILE:argus-record>
                     $<TARGET_FILE:argus-replay> ${PROJECT_SOURCE_DIR})
  set_tests_properties(record_replay PROPERTIES TIMEOUT 180)
  # Every deeper rank on request (unasked_ranks: 1): the judge's RankRequest path gives the
  # same numbers as the single-process run too.
  argus_process_test(launch_equivalence_rank_requests
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/rank_requests_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(launch_equivalence_rank_requests PROPERTIES TIMEOUT 300)
  argus_process_test(launch_equivalence_expected_objective
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/expected_objective_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(launch_equivalence_expected_objective PROPERTIES TIMEOUT 600)
  argus_process_test(launch_equivalence_every_prediction
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/every_prediction_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(launch_equivalence_every_prediction PROPERTIES TIMEOUT 600)
  argus_process_test(launch_equivalence_fused_feedback
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/fused_feedback_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(launch_equivalence_fused_feedback PROPERTIES TIMEOUT 600)
  argus_process_test(launch_equivalence_continuous_feedback
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/fused_feedback_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR} continuous)
  set_tests_properties(launch_equivalence_continuous_feedback PROPERTIES TIMEOUT 600)
  argus_process_test(launch_equivalence_image_measurement
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/image_measurement_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(launch_equivalence_image_measurement PROPERTIES TIMEOUT 600)
  argus_process_test(launch_faults
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/launch_faults_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE_DIR:argus-world> ${PROJECT_SOURCE_DIR})
  set_tests_properties(launch_faults PROPERTIES TIMEOUT 300)
endif()
if(ARGUS_WITH_DDS)
  argus_process_test(multihost_netns
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/multihost_test.sh
                   ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:argus-world> $<TARGET_FILE:argus-sim>)
  set_tests_properties(multihost_netns PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  # The same across a lossy network: an 8 s outage and 50 % loss.
  argus_process_test(lossy_network
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/lossy_network_test.sh
                   ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:argus-world> $<TARGET_FILE:argus-sim>
                   $<TARGET_FILE:argus-launch>)
  set_tests_properties(lossy_network PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()
argus_test(deploy_test deploy/compose_test.cpp deploy/cluster_topology_test.cpp)
if(ARGUS_WITH_DDS)
  # The compose files against argus-launch itself, and the image's runtime packages against
  # the built executables (no Docker engine here; no DDS participant either).
  argus_process_test(docker_image bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy/docker_image_test.sh ${PROJECT_SOURCE_DIR}
                     $<TARGET_FILE:argus-launch> $<TARGET_FILE_DIR:argus-world> $<TARGET_FILE_DIR:argus-sim>)
endif()
if(TARGET argus-report)
  argus_process_test(argus_report
           bash ${CMAKE_CURRENT_SOURCE_DIR}/report/report_test.sh
                   $<TARGET_FILE:argus-sim> $<TARGET_FILE:argus-report> ${PROJECT_SOURCE_DIR})
  set_tests_properties(argus_report PROPERTIES TIMEOUT 300)
endif()
if(ARGUS_WITH_DDS)
  argus_process_test(realtime_fault
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/realtime_fault_test.sh
                   $<TARGET_FILE:argus-launch> ${PROJECT_SOURCE_DIR})
  set_tests_properties(realtime_fault PROPERTIES TIMEOUT 300)
  argus_process_test(rejoin
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/rejoin_test.sh
                   $<TARGET_FILE:argus-launch> ${PROJECT_SOURCE_DIR})
  set_tests_properties(rejoin PROPERTIES TIMEOUT 300)
  # argus-launch restarts crashed agents, which catch up (tests/integration/restart_test.sh).
  foreach(restart "tracker_rejoin:fast:tracker" "coordinator_rejoin:fast:coordinator"
                  "judge_rejoin:fast-agents:judge referee" "fusion_rejoin:fast:fusion"
                  "referee_rejoin:fast-agents:referee" "sensor_rejoin:fast-agents:sensor")
    string(REPLACE ":" ";" parts "${restart}")
    list(GET parts 0 name)
    list(GET parts 1 system)
    list(GET parts 2 roles)
    separate_arguments(roles)
    argus_process_test(${name}
             bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/restart_test.sh
                     $<TARGET_FILE:argus-launch> ${PROJECT_SOURCE_DIR} ${system} ${roles})
    set_tests_properties(${name} PROPERTIES TIMEOUT 300)
  endforeach()
  # argus-view follows a real-time run: headless Chromium looks at its page twice (docs/view.md).
  argus_process_test(view_live
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/view_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-view> $<TARGET_FILE:argus-test-intruder>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(view_live PROPERTIES TIMEOUT 180)
  # argus-view --play: a recorded real-time run played back without DDS, looked at as view_live looks.
  argus_process_test(view_play
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/view_play_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-view> $<TARGET_FILE:argus-record>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(view_play PROPERTIES TIMEOUT 240)
  # The agents die with argus-launch; a stopped run keeps what it recorded.
  argus_process_test(launcher_death
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/launcher_death_test.sh
                   $<TARGET_FILE:argus-launch> ${PROJECT_SOURCE_DIR})
  set_tests_properties(launcher_death PROPERTIES TIMEOUT 300)
  # 16 sensor agents over a discovery server in real time (its server's port from its domain).
  argus_process_test(scale_discovery_server
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/scale_test.sh
                   $<TARGET_FILE:argus-launch> ${PROJECT_SOURCE_DIR})
  set_tests_properties(scale_discovery_server PROPERTIES TIMEOUT 600)
endif()
if(ARGUS_WITH_DDS)
  # docs/protocol.md's topic table is the wire contract's (argus-contract prints it).
  argus_process_test(contract_docs $<TARGET_FILE:argus-contract> --check ${PROJECT_SOURCE_DIR}/docs/protocol.md)
endif()
if(ARGUS_WITH_DDS)
  argus_test(dds_test dds/convert_test.cpp dds/contract_test.cpp dds/doorbell_test.cpp dds/listener_test.cpp dds/raw_test.cpp)
  target_link_libraries(dds_test PRIVATE Argus::dds)
  # An agent as a process fed by hand by tests/dds/<role>_process_test.cpp, which reads the
  # executable from ARGUS_AGENT_EXE (each test claims a DDS domain: tests/dds/test_domain.hpp).
  foreach(role fusion judge)
    add_executable(${role}_process_test dds/${role}_process_test.cpp)
    argus_target_options(${role}_process_test)
    target_link_libraries(${role}_process_test PRIVATE Argus::dds GTest::gtest GTest::gtest_main)
    target_compile_definitions(${role}_process_test PRIVATE ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               ARGUS_AGENT_EXE="$<TARGET_FILE:argus-${role}>")
    add_dependencies(${role}_process_test argus-${role})
    argus_process_test(${role}_process ${role}_process_test)
    set_tests_properties(${role}_process PROPERTIES TIMEOUT 120)
  endforeach()
endif()
argus_test(optimize_test optimize/flexible_tolerance_test.cpp optimize/initial_configuration_test.cpp)
argus_process_test(argus_optimize_cli
         bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/argus_optimize_test.sh
                 $<TARGET_FILE:argus-optimize> $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR})
set_tests_properties(argus_optimize_cli PROPERTIES TIMEOUT 300)
argus_process_test(learned_keeps_up
         bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/learned_keeps_up_test.sh
                 $<TARGET_FILE:argus-optimize> $<TARGET_FILE:argus-train> $<TARGET_FILE:argus-sim> ${PROJECT_SOURCE_DIR})
set_tests_properties(learned_keeps_up PROPERTIES TIMEOUT 300)
# Strict inputs from outside (docs/scenarios.md, "Limits and strict reading"): 500 mutated
# scenarios and command lines, each run with finite outputs or refused with exit 2 and nothing
# written, none hanging. Debian's python3, standard library only.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
argus_process_test(scenario_fuzz ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scenario_fuzz.py
                   --sim $<TARGET_FILE:argus-sim> --scenarios ${PROJECT_SOURCE_DIR}/deploy/scenarios
                   --work ${CMAKE_CURRENT_BINARY_DIR}/scenario_fuzz --cases 500 --seed 1 --timeout 60 --jobs 2)
set_tests_properties(scenario_fuzz PROPERTIES TIMEOUT 900)
if(ARGUS_WITH_DDS)
  argus_process_test(argus_train_cli
           bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/argus_train_test.sh
                   $<TARGET_FILE:argus-train> $<TARGET_FILE:argus-sim> $<TARGET_FILE:argus-launch> ${PROJECT_SOURCE_DIR})
  set_tests_properties(argus_train_cli PROPERTIES TIMEOUT 300)
endif()

# Hostile participants without security (tests/integration/intruder_test.sh): forged
# decisions, verdicts and a proposal flood, each refused with its sender named.
if(ARGUS_WITH_DDS)
  add_executable(argus-test-intruder dds/intruder.cpp)
  argus_target_options(argus-test-intruder)
  target_link_libraries(argus-test-intruder PRIVATE Argus::dds CLI11::CLI11)
  argus_process_test(intruders
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/intruder_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim> $<TARGET_FILE:argus-test-intruder>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(intruders PROPERTIES TIMEOUT 600)
  # The same intruder against a run under DDS-Security, which must equal argus-sim's.
  argus_process_test(secured_run
           bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/secured_run_test.sh
                   $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim> $<TARGET_FILE:argus-contract>
                   $<TARGET_FILE:argus-test-intruder> ${PROJECT_SOURCE_DIR})
  # Alone: beside the long lossy_network run, Fast DDS 2.9.1's security handshakes stalled in all
  # three attempts once (docs/security.md, "Known problem"); alone they complete in seconds.
  set_tests_properties(secured_run PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# >>> DDS-Security (tests/dds/security_test.cpp, docs/security.md) >>>
# The documents derived from the wire contract, and real participants over UDP on loopback
# with keys that deploy/security/make-keys.sh makes for the run (it calls argus-contract). The
# test runs itself again as its peer processes, so it has a main of its own; each test claims a
# DDS domain (tests/dds/test_domain.hpp).
if(ARGUS_WITH_DDS)
  add_executable(security_test dds/security_test.cpp)
  argus_target_options(security_test)
  target_link_libraries(security_test PRIVATE Argus::dds GTest::gtest)
  target_compile_definitions(security_test PRIVATE ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             ARGUS_MAKE_KEYS="${PROJECT_SOURCE_DIR}/deploy/security/make-keys.sh"
                             ARGUS_CONTRACT_EXE="$<TARGET_FILE:argus-contract>")
  add_dependencies(security_test argus-contract)
  gtest_discover_tests(security_test TEST_PREFIX "Security." DISCOVERY_TIMEOUT 30
                       PROPERTIES TIMEOUT 120 LABELS integration)
endif()
# <<< DDS-Security <<<

# Interoperability with another vendor's DDS (tests/interop/): a C program on Eclipse Cyclone
# DDS plays bakhtari2008's referee in a live lockstep run of the Argus agents, its types generated
# from idl/argus.idl by Cyclone's idlc here (nothing generated is committed). Built only where
# Cyclone DDS is found: Debian's cyclonedds-dev (C API, CMake package) and cyclonedds-tools
# (idlc), both installed by tools/install-deps.sh.
if(ARGUS_WITH_DDS)
  find_package(CycloneDDS CONFIG QUIET)
  find_program(ARGUS_CYCLONE_IDLC idlc)
  include(CheckLanguage)
  check_language(C)
  if(NOT CycloneDDS_FOUND OR NOT TARGET CycloneDDS::ddsc)
    message(STATUS "Cyclone DDS not found (Debian: cyclonedds-dev): the test interop_cyclone_referee is skipped")
  elseif(NOT ARGUS_CYCLONE_IDLC)
    message(STATUS "Cyclone DDS's idlc not found (Debian: cyclonedds-tools): the test interop_cyclone_referee is skipped")
  elseif(NOT CMAKE_C_COMPILER)
    message(STATUS "No C compiler: the test interop_cyclone_referee is skipped")
  else()
    enable_language(C)
    set(ARGUS_CYCLONE_OUT ${CMAKE_CURRENT_BINARY_DIR}/interop/generated)
    add_custom_command(
      OUTPUT ${ARGUS_CYCLONE_OUT}/argus.c ${ARGUS_CYCLONE_OUT}/argus.h
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ARGUS_CYCLONE_OUT}
      COMMAND ${ARGUS_CYCLONE_IDLC} -o ${ARGUS_CYCLONE_OUT} ${PROJECT_SOURCE_DIR}/idl/argus.idl
      DEPENDS ${PROJECT_SOURCE_DIR}/idl/argus.idl
      COMMENT "idlc (Cyclone DDS): generating C types from argus.idl"
      VERBATIM)
    # Generated code: the standard, not our warnings.
    add_library(argus_cyclone_msgs STATIC ${ARGUS_CYCLONE_OUT}/argus.c)
    set_target_properties(argus_cyclone_msgs PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_include_directories(argus_cyclone_msgs SYSTEM PUBLIC ${ARGUS_CYCLONE_OUT})
    target_link_libraries(argus_cyclone_msgs PUBLIC CycloneDDS::ddsc)
    add_executable(cyclone_referee interop/cyclone_referee.c)
    set_target_properties(cyclone_referee PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(cyclone_referee PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wstrict-prototypes)
    target_link_libraries(cyclone_referee PRIVATE argus_cyclone_msgs m)
    argus_process_test(interop_cyclone_referee
             bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/cyclone_referee_test.sh
                     $<TARGET_FILE:argus-launch> $<TARGET_FILE:argus-sim> $<TARGET_FILE:cyclone_referee>
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(interop_cyclone_referee PROPERTIES TIMEOUT 300)
  endif()
endif()

# Installing and packaging (tests/package/): `cmake --install` into a scratch prefix under the
# build dir (the fixture), a separate project built against it with find_package(Argus), the
# installed argus-launch and argus-report run from it, and the .deb CPack makes, unpacked with
# dpkg-deb -x. Nothing here builds Argus again: install and cpack copy what is built.
set(ARGUS_PACKAGE_WORK ${CMAKE_BINARY_DIR}/package-test)
if(ARGUS_WITH_DDS)
  set(ARGUS_PACKAGE_DDS ON)
else()
  set(ARGUS_PACKAGE_DDS OFF)
endif()
add_test(NAME package_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh
                 ${CMAKE_BINARY_DIR} ${ARGUS_PACKAGE_WORK}/prefix ${CMAKE_INSTALL_LIBDIR} ${ARGUS_PACKAGE_DDS}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP argus_installed TIMEOUT 120 LABELS integration)
add_test(NAME package_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.sh
                 ${PROJECT_SOURCE_DIR} ${ARGUS_PACKAGE_WORK}/prefix ${ARGUS_PACKAGE_WORK}/consumer
                 ${PROJECT_VERSION} ${ARGUS_PACKAGE_DDS})
set_tests_properties(package_consumer PROPERTIES FIXTURES_REQUIRED argus_installed TIMEOUT 300 LABELS integration)
if(ARGUS_WITH_DDS)
  argus_process_test(package_installed_launch bash ${CMAKE_CURRENT_SOURCE_DIR}/package/installed_launch_test.sh
                     ${ARGUS_PACKAGE_WORK}/prefix ${ARGUS_PACKAGE_WORK}/launch)
  set_tests_properties(package_installed_launch PROPERTIES FIXTURES_REQUIRED argus_installed TIMEOUT 180)
endif()
add_test(NAME package_deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.sh
                 ${CMAKE_BINARY_DIR} ${ARGUS_PACKAGE_WORK}/deb ${PROJECT_VERSION} ${CMAKE_INSTALL_LIBDIR}
                 ${ARGUS_PACKAGE_DDS})
set_tests_properties(package_deb PROPERTIES TIMEOUT 300 LABELS integration)

# The rooms' layering (docs/design.md): no room includes one it must not reach.
argus_process_test(include_layers ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers/include_layers_test.py
                   ${PROJECT_SOURCE_DIR})
