# mavlink/: MAVLink 2 as aloft speaks it (docs/mavlink.md): the checksum, the ten messages' codec
# and the framing with signing (aloft_mavlink, pure: no I/O, time passed in), and the byte links
# over UDP and serial ports (aloft_mavlink_link, the thin adapter to the operating system).
# Signing takes the bus's key file and replay rule (aloft_bus) and libsodium's SHA-256.
# The imported target is local to the folder that finds it (bus/ finds it for itself).
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

add_library(aloft_mavlink STATIC checksum.cpp message_codec.cpp frame.cpp)
target_include_directories(aloft_mavlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_mavlink PUBLIC aloft_bus PRIVATE PkgConfig::SODIUM aloft_options)
target_compile_features(aloft_mavlink PUBLIC cxx_std_20)

add_library(aloft_mavlink_link STATIC link.cpp)
target_include_directories(aloft_mavlink_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_mavlink_link PRIVATE aloft_options)
target_compile_features(aloft_mavlink_link PUBLIC cxx_std_20)
