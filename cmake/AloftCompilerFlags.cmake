# Warnings and sanitizers applied to every aloft target through the aloft_options interface.
add_library(aloft_options INTERFACE)
target_compile_options(aloft_options INTERFACE -Wall -Wextra -Wpedantic)
# A warning is an error in every aloft target, with GCC and clang alike (CI builds both: the tests
# with GCC, the fuzz targets with clang). -DALOFT_WERROR=OFF for a compiler newer than Debian 12's
# whose new warnings should not stop a build.
option(ALOFT_WERROR "Treat compiler warnings as errors in aloft's own targets" ON)
if(ALOFT_WERROR)
  target_compile_options(aloft_options INTERFACE -Werror)
endif()
# GCC 12 warns falsely of overlapping memcpy inside std::string's operator+ once it is inlined
# (GCC bug 105651, fixed in 13): the warning says nothing about aloft's code, so it is off there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(aloft_options INTERFACE -Wno-restrict)
endif()
# Under the sanitizers GCC's flow analysis sees their instrumentation, not the program, and warns
# of maybe-uninitialized values that are not (GCC's manual says as much; here: std::regex's
# std::function inside the loop tests under ASan). The plain build keeps the warning as an error.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND (ALOFT_SANITIZE OR ALOFT_SANITIZE_THREAD))
  target_compile_options(aloft_options INTERFACE -Wno-maybe-uninitialized)
endif()
if(ALOFT_SANITIZE)
  target_compile_options(aloft_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(aloft_options INTERFACE -fsanitize=address,undefined)
endif()
if(ALOFT_SANITIZE_THREAD)
  target_compile_options(aloft_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(aloft_options INTERFACE -fsanitize=thread)
endif()
