# lib/geometry: points, polygons, segments, exact line of sight, FCL collision checks.
aloft_add_part(geometry)
target_link_libraries(aloft_geometry PUBLIC Eigen3::Eigen PRIVATE fcl)
