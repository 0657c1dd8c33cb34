# A project outside aloft's tree that builds against the installed package (tests/package): the
# way docs/install.md tells an integrator to use it.
cmake_minimum_required(VERSION 3.25)
project(aloft_consumer LANGUAGES CXX)

find_package(aloft 0.1 REQUIRED COMPONENTS lcmtypes)

add_executable(aloft-consumer main.cpp)
target_link_libraries(aloft-consumer PRIVATE aloft::aloft aloft::lcmtypes)
