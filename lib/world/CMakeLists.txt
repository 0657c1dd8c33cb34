# lib/world: the mission and scenario (loader, validator), roads, random worlds, the shared
# motion and observation models, the camera and what the sensors report.
aloft_add_part(world)
target_link_libraries(aloft_world PRIVATE yaml-cpp)
