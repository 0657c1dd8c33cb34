# bus/: signed LCM (docs/bus-signing.md), after MAVLink 2's message signing: the key file, the
# signature and replay rule (pure), and SignedBus, the thin adapter over lcm::LCM that every aloft
# program on the bus publishes and subscribes through. libsodium does the HMAC; libaloft stays
# free of it and of LCM.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

# The one LCM codec (lcm_codec.hpp: encode, and decode with the exact-size rule), header-only and
# free of liblcm's runtime, so the bridge, the tools, the tests and the fuzz targets all use it.
add_library(aloft_lcm_codec INTERFACE)
target_include_directories(aloft_lcm_codec INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(aloft_lcm_codec INTERFACE cxx_std_20)

add_library(aloft_bus STATIC bus_key.cpp signature.cpp signed_bus.cpp)
target_include_directories(aloft_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_bus PUBLIC PkgConfig::LCM aloft_lcm_codec
                                PRIVATE PkgConfig::SODIUM aloft_options)
target_compile_features(aloft_bus PUBLIC cxx_std_20)

# lcm-spy still shows every channel decoded when the bus is signed: lcm_spy_live's check
# (lcmtypes/check_gui.sh) with an aloft-sim that signs (signed_sim.sh gives it a fresh key).
if(ALOFT_BUILD_TOOLS)
  file(GLOB lcm_type_files ${PROJECT_SOURCE_DIR}/lcmtypes/*.lcm)
  list(LENGTH lcm_type_files type_count)
  add_test(NAME lcm_spy_live_signed
    COMMAND ${PROJECT_SOURCE_DIR}/lcmtypes/check_gui.sh spy ${PROJECT_SOURCE_DIR}/tools/aloft
            ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/signed_sim.sh
            ${PROJECT_SOURCE_DIR}/config/scenarios/default.yaml 7810 ${type_count}
            ${CMAKE_BINARY_DIR}/lcmtypes/spy-probe.jar
            ALOFT_MISSION=mission_t ALOFT_VEHICLE_STATE=vehicle_state_t
            ALOFT_DETECTIONS=detections_t ALOFT_SCORE=score_t)
  set(signed_sim_env ALOFT_SIGNED_SIM=$<TARGET_FILE:aloft-sim>
                     ALOFT_SIGNED_SIM_KEY=${CMAKE_CURRENT_BINARY_DIR}/spy-test.key)
  set_tests_properties(lcm_spy_live_signed PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 150
                       ENVIRONMENT "${signed_sim_env}")
endif()
