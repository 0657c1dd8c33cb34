# What `cmake --install` writes that names the prefix it installs to: aloftd's configuration (in
# SYSCONFDIR, which is /etc for the prefixes / and /usr), the systemd units (their ExecStart= and
# LoadCredential= paths) and aloft.pc. The prefix is known only when installing (`--prefix P`, or
# CPack's), so cmake/AloftPackage.cmake runs this file then (install(CODE)), after setting the
# ALOFT_INSTALL_* variables to what was configured; included with ALOFT_INSTALL_NOW unset, it only
# defines aloft_full_install_dir, which the .deb's conffiles list uses at configure time.

# OUT: DIR (relative to PREFIX, or absolute) as an absolute path, as GNUInstallDirs'
# CMAKE_INSTALL_FULL_<KIND> would name it for PREFIX: SYSCONFDIR is /etc for / and /usr, and
# /etc/opt/... for /opt/...; everything else is PREFIX/DIR.
function(aloft_full_install_dir out kind dir prefix)
  string(REGEX REPLACE "/+$" "" prefix "${prefix}")  # "/" becomes ""
  if(IS_ABSOLUTE "${dir}")
    set(full "${dir}")
  elseif(kind STREQUAL "SYSCONFDIR" AND prefix MATCHES "^(/usr)?$")
    set(full "/${dir}")
  elseif(kind STREQUAL "SYSCONFDIR" AND prefix MATCHES "^/opt/"
         AND NOT prefix MATCHES "^/opt/homebrew")
    set(full "/${dir}${prefix}")
  else()
    set(full "${prefix}/${dir}")
  endif()
  set(${out} "${full}" PARENT_SCOPE)
endfunction()

if(NOT ALOFT_INSTALL_NOW)
  return()
endif()

set(prefix "${CMAKE_INSTALL_PREFIX}")
aloft_full_install_dir(bindir BINDIR "${ALOFT_INSTALL_BINDIR}" "${prefix}")
aloft_full_install_dir(sysconfdir SYSCONFDIR "${ALOFT_INSTALL_SYSCONFDIR}" "${prefix}")
aloft_full_install_dir(datadir DATADIR "${ALOFT_INSTALL_DATADIR}" "${prefix}")
aloft_full_install_dir(libdir LIBDIR "${ALOFT_INSTALL_LIBDIR}" "${prefix}")
aloft_full_install_dir(includedir INCLUDEDIR "${ALOFT_INSTALL_INCLUDEDIR}" "${prefix}")
aloft_full_install_dir(unitdir UNITDIR "${ALOFT_INSTALL_UNITDIR}" "${prefix}")

# The configured copies are made in a folder of their own per destination, so two installs at
# once (the package tests run `cmake --install` and CPack side by side) cannot mix them.
string(MD5 stage_key "$ENV{DESTDIR}|${prefix}")
set(stage "${ALOFT_INSTALL_STAGE_DIR}/${stage_key}")
file(MAKE_DIRECTORY "${stage}")

# aloftd's configuration: the documented defaults, where the unit's --config reads them.
file(INSTALL DESTINATION "${sysconfdir}/aloft" TYPE FILE RENAME aloftd.yaml
     FILES "${ALOFT_INSTALL_DAEMON_CONFIG}")
# aloft-mavlink's, as documented (its unit's --config).
if(ALOFT_INSTALL_BRIDGE_CONFIG)
  file(INSTALL DESTINATION "${sysconfdir}/aloft" TYPE FILE FILES "${ALOFT_INSTALL_BRIDGE_CONFIG}")
endif()

# The units, filled with the paths of this install (the templates' variables are
# systemd/*.service.in's).
set(ALOFT_UNIT_BINDIR "${bindir}")
set(ALOFT_UNIT_CONFDIR "${sysconfdir}/aloft")
set(ALOFT_UNIT_SCENARIODIR "${datadir}/aloft/scenarios")
foreach(unit IN LISTS ALOFT_INSTALL_UNITS)
  configure_file("${ALOFT_INSTALL_UNIT_TEMPLATE_DIR}/${unit}.service.in" "${stage}/${unit}.service"
                 @ONLY)
  file(INSTALL DESTINATION "${unitdir}" TYPE FILE FILES "${stage}/${unit}.service")
endforeach()

# aloft.pc, its variables are cmake/aloft.pc.in's.
set(ALOFT_PC_PREFIX "${prefix}")
set(ALOFT_PC_LIBDIR "${libdir}")
set(ALOFT_PC_INCLUDEDIR "${includedir}")
configure_file("${ALOFT_INSTALL_PC_TEMPLATE}" "${stage}/aloft.pc" @ONLY)
file(INSTALL DESTINATION "${libdir}/pkgconfig" TYPE FILE FILES "${stage}/aloft.pc")
