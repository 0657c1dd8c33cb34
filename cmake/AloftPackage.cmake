# The installed package, from `cmake --install` and CPack's .deb; docs/install.md says what goes
# where. The programs install themselves (install(TARGETS) in their folders); here the rest:
#   libaloft       its static libraries, public headers, aloftConfig.cmake (aloft::aloft),
#                  aloft.pc
#   LCM types      the .lcm files, the C++ headers lcm-gen makes (aloft::lcmtypes) and the Java jar
#                  (lcmtypes/CMakeLists.txt)
#   configuration  aloftd's /etc file (the documented defaults) and the shipped scenarios
#   units          systemd/*.service.in filled with the paths of the install
# Included from the top CMakeLists.txt after every subdirectory, so all targets exist.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# libaloft's targets: one static library per part and the umbrella `aloft` (lib/CMakeLists.txt).
if(NOT DEFINED ALOFT_LIBRARY_TARGETS)
  set(ALOFT_LIBRARY_TARGETS aloft)
endif()

set(ALOFT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/aloft)
# systemd's unit folder under the prefix (`pkg-config --variable=systemdsystemunitdir systemd`
# names /lib/systemd/system for /; systemd reads /usr/lib and /usr/local/lib's too). Relative to
# the prefix, or absolute.
set(ALOFT_SYSTEMD_UNIT_DIR lib/systemd/system CACHE STRING
    "Where `cmake --install` puts the systemd units (relative to the prefix, or absolute)")
# The .deb installs under this prefix whatever the build's CMAKE_INSTALL_PREFIX.
set(ALOFT_DEB_PREFIX /usr CACHE STRING "The prefix of the .deb CPack builds")

# --- libaloft -----------------------------------------------------------------------------------
install(TARGETS ${ALOFT_LIBRARY_TARGETS} EXPORT aloftTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/include/aloft DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT aloftTargets NAMESPACE aloft:: DESTINATION ${ALOFT_INSTALL_CMAKEDIR})
install(TARGETS aloft_lcmtypes EXPORT aloftLcmtypesTargets)
install(EXPORT aloftLcmtypesTargets NAMESPACE aloft:: DESTINATION ${ALOFT_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/aloftConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/package/aloftConfig.cmake
                              INSTALL_DESTINATION ${ALOFT_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/aloftConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/package/aloftConfig.cmake
              ${CMAKE_BINARY_DIR}/package/aloftConfigVersion.cmake
        DESTINATION ${ALOFT_INSTALL_CMAKEDIR})

# aloft.pc's Libs: the static libraries, each before those it links (a linker reads an archive
# once, left to right), then fcl's libraries.
set(aloft_pc_remaining ${ALOFT_LIBRARY_TARGETS})
foreach(target IN LISTS aloft_pc_remaining)
  set(aloft_pc_uses_${target} "")
  get_target_property(links ${target} LINK_LIBRARIES)
  get_target_property(interface_links ${target} INTERFACE_LINK_LIBRARIES)
  foreach(link IN LISTS links interface_links)
    string(REGEX REPLACE "^\\$<[A-Z_]+:(.*)>$" "\\1" link "${link}")
    if(link IN_LIST ALOFT_LIBRARY_TARGETS)
      list(APPEND aloft_pc_uses_${target} ${link})
    endif()
  endforeach()
endforeach()
set(aloft_pc_libs "")
while(aloft_pc_remaining)
  set(next "")
  foreach(target IN LISTS aloft_pc_remaining)  # the first that no remaining target links
    set(used FALSE)
    foreach(user IN LISTS aloft_pc_remaining)
      if(target IN_LIST aloft_pc_uses_${user})
        set(used TRUE)
      endif()
    endforeach()
    if(NOT used)
      set(next ${target})
      break()
    endif()
  endforeach()
  if(NOT next)
    message(FATAL_ERROR "aloft.pc: the library targets link in a cycle: ${aloft_pc_remaining}")
  endif()
  list(REMOVE_ITEM aloft_pc_remaining ${next})
  get_target_property(type ${next} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    get_target_property(name ${next} OUTPUT_NAME)
    if(NOT name)
      set(name ${next})
    endif()
    string(APPEND aloft_pc_libs " -l${name}")
  endif()
endwhile()
pkg_check_modules(ALOFT_PC_FCL QUIET fcl)
if(ALOFT_PC_FCL_FOUND)
  set(fcl_ldflags "")
  foreach(dir IN LISTS ALOFT_PC_FCL_LIBRARY_DIRS)
    if(NOT dir IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES)
      string(APPEND fcl_ldflags " -L${dir}")
    endif()
  endforeach()
  foreach(library IN LISTS ALOFT_PC_FCL_LIBRARIES)
    string(APPEND fcl_ldflags " -l${library}")
  endforeach()
else()
  set(fcl_ldflags "-lfcl -lccd -lm")
endif()
string(STRIP "${aloft_pc_libs}${fcl_ldflags}" aloft_pc_libs)

# --- configuration ------------------------------------------------------------------------------
install(FILES ${PROJECT_SOURCE_DIR}/config/default.yaml ${PROJECT_SOURCE_DIR}/config/README.md
              ${PROJECT_SOURCE_DIR}/config/aloft-mavlink.yaml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/aloft/config)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/scenarios/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/aloft/scenarios FILES_MATCHING PATTERN "*.yaml")

# --- what names the prefix: aloftd's /etc file, the units, aloft.pc (cmake/AloftInstallPaths.cmake)
set(aloft_units "")
if(TARGET aloft-sim)  # the units are for programs built with ALOFT_BUILD_TOOLS
  set(aloft_units aloftd aloft-sim aloft-mavlink)
endif()
install(CODE "
set(ALOFT_INSTALL_NOW TRUE)
set(ALOFT_INSTALL_BINDIR [==[${CMAKE_INSTALL_BINDIR}]==])
set(ALOFT_INSTALL_SYSCONFDIR [==[${CMAKE_INSTALL_SYSCONFDIR}]==])
set(ALOFT_INSTALL_DATADIR [==[${CMAKE_INSTALL_DATADIR}]==])
set(ALOFT_INSTALL_LIBDIR [==[${CMAKE_INSTALL_LIBDIR}]==])
set(ALOFT_INSTALL_INCLUDEDIR [==[${CMAKE_INSTALL_INCLUDEDIR}]==])
set(ALOFT_INSTALL_UNITDIR [==[${ALOFT_SYSTEMD_UNIT_DIR}]==])
set(ALOFT_INSTALL_STAGE_DIR [==[${CMAKE_BINARY_DIR}/package/install]==])
set(ALOFT_INSTALL_DAEMON_CONFIG [==[${PROJECT_SOURCE_DIR}/config/default.yaml]==])
set(ALOFT_INSTALL_BRIDGE_CONFIG [==[${PROJECT_SOURCE_DIR}/config/aloft-mavlink.yaml]==])
set(ALOFT_INSTALL_UNITS [==[${aloft_units}]==])
set(ALOFT_INSTALL_UNIT_TEMPLATE_DIR [==[${PROJECT_SOURCE_DIR}/systemd]==])
set(ALOFT_INSTALL_PC_TEMPLATE [==[${CMAKE_CURRENT_LIST_DIR}/aloft.pc.in]==])
set(ALOFT_PC_VERSION [==[${PROJECT_VERSION}]==])
set(ALOFT_PC_REQUIRES [==[eigen3 yaml-cpp]==])
set(ALOFT_PC_LIBS [==[${aloft_pc_libs}]==])
include([==[${CMAKE_CURRENT_LIST_DIR}/AloftInstallPaths.cmake]==])
")

# --- the .deb (CPack) ---------------------------------------------------------------------------
# `cpack -G DEB` in the build folder (or tools/aloft package) makes aloft_VERSION_ARCH.deb: one
# package with the programs, units, configuration, library and headers. CPack's DEB generator
# installs with DESTDIR and CMAKE_INSTALL_PREFIX=ALOFT_DEB_PREFIX, so the paths computed when
# installing are the package's (/usr/bin, /etc/aloft).
include(${CMAKE_CURRENT_LIST_DIR}/AloftInstallPaths.cmake)
aloft_full_install_dir(aloft_deb_sysconfdir SYSCONFDIR "${CMAKE_INSTALL_SYSCONFDIR}"
                       "${ALOFT_DEB_PREFIX}")
# dpkg keeps a conffile the administrator changed across upgrades (and asks).
file(WRITE ${CMAKE_BINARY_DIR}/package/deb/conffiles
     "${aloft_deb_sysconfdir}/aloft/aloftd.yaml\n${aloft_deb_sysconfdir}/aloft/aloft-mavlink.yaml\n")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aloft)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "aloft developers")
set(CPACK_PACKAGE_CONTACT "aloft developers <aloft@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "belief-space planning autonomy for a UAV")
set(CPACK_PACKAGING_INSTALL_PREFIX ${ALOFT_DEB_PREFIX})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # aloft_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.invalid/aloft/README.md")
# The synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY; this is the long description under it.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "aloftd, the onboard daemon, and its systemd unit (sandboxed, with a watchdog);
aloft-sim, the simulated vehicle and world, with its unit for hardware-in-the-loop benches;
aloft-mavlink, the vehicle bridge to a MAVLink autopilot (PX4, ArduPilot), with its unit;
the tools (aloft-bench, aloft-plot, aloft-view, aloft-monitor); libaloft, its headers, CMake
package (aloft::aloft) and pkg-config file; the LCM types (.lcm, C++ headers, Java jar).
The units start once the bus key is in place: 32 random bytes, mode 0600, in
${aloft_deb_sysconfdir}/aloft/bus.key.")
# The programs' Depends from the shared libraries they load (dpkg-shlibdeps, in dpkg-dev).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Building against libaloft (static) also needs what it links.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, libfcl-dev, libyaml-cpp-dev, liblcm-dev")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_BINARY_DIR}/package/deb/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/")
include(CPack)
