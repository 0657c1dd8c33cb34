add_subdirectory(unit)
add_subdirectory(fuzz)
# aloft's MAVLink 2 checked against node-mavlink (npm), both ways.
add_subdirectory(mavlink_wire)
add_subdirectory(package)
# The layering of libaloft holds (lib/layers.txt).
add_subdirectory(layering)
if(ALOFT_BUILD_TOOLS)
  add_subdirectory(integration)
endif()
# ThreadSanitizer builds: the proof that tests/tsan.supp hides no race in aloft's LCM handlers.
if(ALOFT_SANITIZE_THREAD)
  add_subdirectory(tsan)
endif()
