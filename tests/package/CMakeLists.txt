# The installed package (docs/install.md), label `package`; package_test.sh says what each checks.
#   package_install             `cmake --install` into a scratch prefix, and the tree it made
#   package_consumer_cmake      a project outside the tree, find_package(aloft), built and run
#   package_consumer_pkgconfig  the same main.cpp compiled with `pkg-config --cflags --libs aloft`
#   package_deb                 CPack's .deb, extracted into a scratch root (dpkg -x, never -i):
#                               paths, conffiles, Depends, `systemd-analyze verify` on its units
# They install what `all` builds, and the units need aloft-sim: only with the tools. They took
# 2 minutes together one after another on 2 cores already busy with other builds (the .deb's
# dpkg-shlibdeps most of it); the timeout leaves room for a busier machine.
if(NOT ALOFT_BUILD_TOOLS)
  return()
endif()
set(script ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh)
set(work ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME package_install COMMAND ${script} install ${CMAKE_BINARY_DIR} ${work}/install)
add_test(NAME package_consumer_cmake
  COMMAND ${script} cmake ${CMAKE_BINARY_DIR} ${work}/install ${CMAKE_CXX_COMPILER})
add_test(NAME package_consumer_pkgconfig
  COMMAND ${script} pkgconfig ${CMAKE_BINARY_DIR} ${work}/install ${CMAKE_CXX_COMPILER})
add_test(NAME package_deb COMMAND ${script} deb ${CMAKE_BINARY_DIR} ${work}/deb)
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP aloft_installed)
set_tests_properties(package_consumer_cmake package_consumer_pkgconfig
                     PROPERTIES FIXTURES_REQUIRED aloft_installed)
set_tests_properties(package_install package_consumer_cmake package_consumer_pkgconfig package_deb
                     PROPERTIES LABELS package TIMEOUT 300 SKIP_RETURN_CODE 77)
