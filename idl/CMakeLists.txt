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
target_include_directories(argus_msgs SYSTEM PUBLIC ${ARGUS_IDL_OUT})
target_link_libraries(argus_msgs PUBLIC fastrtps fastcdr)
