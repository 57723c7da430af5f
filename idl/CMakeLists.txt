# The wire contract: fastddsgen turns argus.idl into C++ types and their CDR support at build
# time. Nothing generated is committed.
set(ARGUS_IDL ${CMAKE_CURRENT_SOURCE_DIR}/argus.idl)
set(ARGUS_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(ARGUS_IDL_SOURCES
  ${ARGUS_IDL_OUT}/argus.cxx
  ${ARGUS_IDL_OUT}/argusPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${ARGUS_IDL_SOURCES} ${ARGUS_IDL_OUT}/argus.h ${ARGUS_IDL_OUT}/argusPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ARGUS_IDL_OUT}
  COMMAND ${FASTDDSGEN} -replace -d ${ARGUS_IDL_OUT} ${ARGUS_IDL}
  DEPENDS ${ARGUS_IDL}
  COMMENT "fastddsgen: generating the Argus wire types from argus.idl"
  VERBATIM)

add_library(argus_msgs ${ARGUS_IDL_SOURCES})
add_library(Argus::msgs ALIAS argus_msgs)
# Generated code: compiled with the standard but without our warnings.
target_compile_features(argus_msgs PUBLIC cxx_std_20)
# Installed, the generated headers go to include/argus/msgs: argus/dds/*.hpp include them by
# their bare names (argus.h, argusPubSubTypes.h), which must not sit in include/ itself.
set(ARGUS_MSGS_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/argus/msgs)
# (Not SYSTEM there: CMake 3.25 exports a relative SYSTEM directory without its prefix, and an
# imported target's directories are system ones to its consumers anyway.)
target_include_directories(argus_msgs SYSTEM PUBLIC $<BUILD_INTERFACE:${ARGUS_IDL_OUT}>)
target_include_directories(argus_msgs PUBLIC $<INSTALL_INTERFACE:${ARGUS_MSGS_INCLUDEDIR}>)
target_link_libraries(argus_msgs PUBLIC fastrtps fastcdr)
set_target_properties(argus_msgs PROPERTIES EXPORT_NAME msgs)
install(TARGETS argus_msgs EXPORT ArgusTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${ARGUS_IDL_OUT}/argus.h ${ARGUS_IDL_OUT}/argusPubSubTypes.h DESTINATION ${ARGUS_MSGS_INCLUDEDIR})
