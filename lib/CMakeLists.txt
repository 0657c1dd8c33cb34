# libaloft: the pure, single-threaded core. Each part's folder adds its sources to `aloft`.
add_library(aloft STATIC)
include(GNUInstallDirs)
target_include_directories(aloft PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# aloft_options (the warning flags) stays out of the installed package's aloft::aloft.
target_link_libraries(aloft
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:aloft_options> fcl yaml-cpp)
target_compile_features(aloft PUBLIC cxx_std_20)

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(world)
add_subdirectory(sim)
add_subdirectory(belief)
add_subdirectory(planning)
add_subdirectory(execution)
add_subdirectory(config)
