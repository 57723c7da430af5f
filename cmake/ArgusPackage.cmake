# Installing Argus and packaging it (docs/design.md, "The installed layout"). The executables
# and libraries install their own rules beside their targets; this file installs what they
# share: the CMake package of the libraries, the data the executables read, and the .deb.
include(CMakePackageConfigHelpers)

# The CMake package: find_package(Argus CONFIG) with Argus::core, Argus::dds, Argus::msgs.
install(EXPORT ArgusTargets NAMESPACE Argus:: FILE ArgusTargets.cmake DESTINATION ${ARGUS_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/ArgusConfig.cmake.in ${PROJECT_BINARY_DIR}/ArgusConfig.cmake
  INSTALL_DESTINATION ${ARGUS_INSTALL_CMAKEDIR}
  PATH_VARS ARGUS_INSTALL_SHAREDIR)
# Before 1.0 a minor release may change the API (semantic versioning's rule for 0.y.z), so a
# consumer asking for 0.1 accepts 0.1.z only; from 1.0 on this becomes SameMajorVersion.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ArgusConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ArgusConfig.cmake ${PROJECT_BINARY_DIR}/ArgusConfigVersion.cmake
        DESTINATION ${ARGUS_INSTALL_CMAKEDIR})

# What the executables read, under share/argus with the source's relative layout kept: a
# scenario's `policy: ../policies/X.json` resolves in the installed tree as in the source.
install(DIRECTORY deploy/scenarios deploy/dds deploy/policies DESTINATION ${ARGUS_INSTALL_SHAREDIR})
install(PROGRAMS deploy/security/make-keys.sh DESTINATION ${ARGUS_INSTALL_SHAREDIR}/security)
install(FILES deploy/security/README.md DESTINATION ${ARGUS_INSTALL_SHAREDIR}/security)
install(PROGRAMS deploy/multihost/netns-cluster.sh DESTINATION ${ARGUS_INSTALL_SHAREDIR}/multihost)
install(FILES deploy/multihost/README.md DESTINATION ${ARGUS_INSTALL_SHAREDIR}/multihost)

# The .deb: `cpack -G DEB` in the build directory (tests/package/deb_test.sh). The libraries
# are static, so the executables need no RPATH and the package no shared library of its own;
# dpkg-shlibdeps derives Depends from the Debian libraries the executables link.
set(CPACK_PACKAGE_NAME argus)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Sensor dispatching: simulator, multi-process agents over Fast DDS, launcher, reports, library")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # as Debian ships executables (a Release build has no debug info to lose)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "Argus maintainers <argus@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# argus-report's charts (matplotlib), argus-launch --discovery-server, make-keys.sh.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib, fastdds-tools, openssl")
# Only a project building against the installed libraries (find_package(Argus)) needs these.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "libeigen3-dev, libyaml-cpp-dev, nlohmann-json3-dev, libopencv-dev, libspdlog-dev, libfastrtps-dev")
include(CPack)
