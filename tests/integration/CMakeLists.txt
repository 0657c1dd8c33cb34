# HIL integration tests (label `integration`): aloftd, aloft-sim and aloft-bench as real processes
# over real LCM. Each test has its own UDP multicast port (ttl=0); they run one at a time, so the
# jitter test measures the daemon and not its neighbours.
add_executable(hil_test hil_test.cpp hil_support.cpp agreement.cpp)
target_link_libraries(hil_test PRIVATE aloft_lcmtypes aloft_bus aloft_options GTest::gtest_main
                               Threads::Threads)
add_dependencies(hil_test aloftd aloft-sim aloft-bench)
set(hil_work ${CMAKE_CURRENT_BINARY_DIR}/hil-output)
file(MAKE_DIRECTORY ${hil_work})
target_compile_definitions(hil_test PRIVATE
  ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HIL_WORK_DIR="${hil_work}"
  ALOFTD_PATH="$<TARGET_FILE:aloftd>"
  ALOFT_SIM_PATH="$<TARGET_FILE:aloft-sim>")
# The bench's side of every live-against-bench comparison, run once: the default scenario's seeds
# 0-29 under the model closest to a live daemon's (the planner's real CPU time charged, flying the
# previous plan while planning, on a computer as slow as the daemon's at 10x: cost_scale 10, a CPU
# millisecond is 10 ms of the mission, with its deadline of 0.5 s of mission time).
add_test(NAME hil_bench_reference
  COMMAND aloft-bench --scenario ${PROJECT_SOURCE_DIR}/config/scenarios/default.yaml --repeats 30
          --sd measured --budget 0.5 --set cost_scale=10 --set plan_while_flying=true --jobs 1 -q
          --csv ${hil_work}/bench-default.csv)
set_tests_properties(hil_bench_reference PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 300
                     FIXTURES_SETUP hil_bench_reference)
foreach(test_name IN ITEMS
    AMissionFliesToItsEndAndTheDaemonAgreesWithTheBench
    SimKilledMidFlightTheDaemonReportsWithinASecondAndResumesWithANewSim
    DaemonKilledTheVehicleHoversWithinHalfASecondOfSimTime
    DaemonRestartedMidFlightLearnsTheTargetsAlreadyClassified
    GarbageOnEveryInputChannelIsCountedAndTheDaemonKeepsFlying
    GarbageCommandsAreRefusedAndCountedByTheSim
    OnASignedBusForgedAndReplayedMessagesAreDroppedAndCountedAndTheMissionFinishes
    WithoutABusKeyTheDaemonSaysLoudlyThatTheBusIsOpen
    EstimatorJitterWhileThePlannerIsBusyIsReportedAndWithinTwoMilliseconds
    SixteenAgentsOfAThousandParticlesKeepTheEstimatorWithinAMillisecondAndThePlannerInsideItsDeadline)
  add_test(NAME hil_${test_name} COMMAND hil_test --gtest_filter=Hil.${test_name})
  set_tests_properties(hil_${test_name} PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 400)
endforeach()
set_tests_properties(hil_AMissionFliesToItsEndAndTheDaemonAgreesWithTheBench PROPERTIES
                     FIXTURES_REQUIRED hil_bench_reference)

# aloft-mavlink as a process against a minimal autopilot played by the test over real UDP
# (mavlink::open_link, the real codec) and aloftd's side of a private LCM bus: the setpoint rate,
# a waypoint as the NED setpoint, LOCAL_POSITION_NED back as ALOFT_VEHICLE_STATE, the hold on
# command loss, OFFBOARD asked for only when configured or signalled, the finish's land, the
# hand-backs, garbage and wrongly signed frames counted. LCM ports 7761-7768, UDP ports
# 14761-14768.
add_executable(mavlink_bridge_test mavlink_bridge_test.cpp hil_support.cpp)
target_link_libraries(mavlink_bridge_test PRIVATE aloft aloft_bridge aloft_lcmtypes aloft_bus
                                          aloft_mavlink aloft_mavlink_link aloft_options
                                          GTest::gtest_main Threads::Threads)
add_dependencies(mavlink_bridge_test aloft-mavlink)
set(mavlink_bridge_work ${CMAKE_CURRENT_BINARY_DIR}/mavlink-bridge-output)
file(MAKE_DIRECTORY ${mavlink_bridge_work})
target_compile_definitions(mavlink_bridge_test PRIVATE
  ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MAVLINK_BRIDGE_WORK_DIR="${mavlink_bridge_work}"
  ALOFT_MAVLINK_PATH="$<TARGET_FILE:aloft-mavlink>")
foreach(test_name IN ITEMS
    AFlyCommandsWaypointIsTheNedSetpointAndTheVehicleComesBackInAloftsFrame
    SetpointsStreamAtTheConfiguredRate
    CommandsStoppingMakeTheSetpointAHoldWithinTheCommandTimeout
    ItAsksForOffboardOnlyWhenConfiguredOrSignalled
    AFinishInsideAFinishAreaLandsAndReportsFinished
    ItsFailsafesHandTheVehicleBackToHold
    GarbageAndWronglySignedFramesAreCountedAndTheLinkKeepsItsPeer)
  add_test(NAME mavlink_bridge_${test_name}
           COMMAND mavlink_bridge_test --gtest_filter=MavlinkBridge.${test_name})
  set_tests_properties(mavlink_bridge_${test_name} PROPERTIES LABELS integration RUN_SERIAL TRUE
                       TIMEOUT 120)
endforeach()

# The MAVLink path (aloftd -> aloft-mavlink -> MAVLink over UDP -> aloft-sim's PX4 face), as
# real processes; the agreement test shares the bench's reference with the LCM path's.
add_executable(mavlink_hil_test mavlink_hil_test.cpp hil_support.cpp agreement.cpp)
target_link_libraries(mavlink_hil_test PRIVATE aloft aloft_bridge aloft_lcmtypes aloft_bus
                      aloft_mavlink aloft_mavlink_link aloft_options GTest::gtest_main
                      Threads::Threads)
add_dependencies(mavlink_hil_test aloftd aloft-sim aloft-mavlink aloft-bench)
target_compile_definitions(mavlink_hil_test PRIVATE
  ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HIL_WORK_DIR="${hil_work}"
  ALOFTD_PATH="$<TARGET_FILE:aloftd>"
  ALOFT_SIM_PATH="$<TARGET_FILE:aloft-sim>"
  ALOFT_MAVLINK_PATH="$<TARGET_FILE:aloft-mavlink>")
foreach(test_name IN ITEMS
    AMissionFlownThroughTheBridgeScoresAsTheLcmPathDoes
    SignedLinksCountForgedFramesAndTheBridgeHoldsWithinHalfASecondOfAloftdsDeath
    CommandLatencyFromTheBusToTheWireAndThroughTheSim)
  add_test(NAME mavlink_hil_${test_name} COMMAND mavlink_hil_test
           --gtest_filter=MavlinkHil.${test_name})
  set_tests_properties(mavlink_hil_${test_name} PROPERTIES LABELS integration RUN_SERIAL TRUE
                       TIMEOUT 400)
endforeach()
set_tests_properties(mavlink_hil_AMissionFlownThroughTheBridgeScoresAsTheLcmPathDoes PROPERTIES
                     FIXTURES_REQUIRED hil_bench_reference)

# aloft-view over real LCM and HTTP (label `integration`): values, garbage, clients that leave,
# restarts of aloftd and aloft-sim, log replay, bad input.
add_executable(view_test view_test.cpp hil_support.cpp)
target_link_libraries(view_test PRIVATE aloft_lcmtypes aloft_bus aloft_options GTest::gtest_main
                                Threads::Threads PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
add_dependencies(view_test aloft-view aloftd aloft-sim)
set(view_work ${CMAKE_CURRENT_BINARY_DIR}/view-output)
file(MAKE_DIRECTORY ${view_work})
target_compile_definitions(view_test PRIVATE
  ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VIEW_WORK_DIR="${view_work}"
  ALOFT_VIEW_PATH="$<TARGET_FILE:aloft-view>"
  ALOFTD_PATH="$<TARGET_FILE:aloftd>"
  ALOFT_SIM_PATH="$<TARGET_FILE:aloft-sim>")
include(GoogleTest)
gtest_discover_tests(view_test TEST_PREFIX view_ PROPERTIES LABELS integration TIMEOUT 120)

# aloft-view's page in headless Chromium against a live demo at 10x, then a replay of it: the
# known colours at known places on the screenshots, updates arrived, nothing erred.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME view_browser_live_and_replay
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.py
          --view $<TARGET_FILE:aloft-view> --daemon $<TARGET_FILE:aloftd>
          --sim $<TARGET_FILE:aloft-sim> --scenario ${PROJECT_SOURCE_DIR}/config/scenarios/harbour.yaml
          --work ${view_work}/browser)
set_tests_properties(view_browser_live_and_replay PROPERTIES LABELS integration RUN_SERIAL TRUE
                     TIMEOUT 300)

# Every attack of aloft-attack against a live mission at 20x, on a signed and on an open bus
# (tools/bench/hostile-bus --check): aloftd keeps running, its watchdog is fed within half the
# interval, its peak RSS stays under 64 MiB, and each mission the defences should save finishes.
foreach(bus IN ITEMS signed open)
  add_test(NAME hil_hostile_bus_${bus}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/bench/hostile-bus --check
            --bus ${bus} --rate 20)
  set_tests_properties(hil_hostile_bus_${bus} PROPERTIES LABELS integration RUN_SERIAL TRUE
                       TIMEOUT 900 SKIP_RETURN_CODE 77
                       ENVIRONMENT "ALOFT_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()

# aloft-sim --mavlink (label `integration`): the test plays a minimal offboard computer over real
# UDP (offboard refused then taken, arming, a flight to a point, offboard loss to HOLD, garbage
# counted, a stall, the payload's classify intent from LCM, the finish by landing, signing and
# replays, the system id) and stalls the LCM face too. It shares tests/unit/support's MAVLink
# messages, and runs a Simulator of its own for the target's truth. Serial: it streams on a 10 ms
# schedule.
add_executable(sim_mavlink_test sim_mavlink_test.cpp hil_support.cpp)
target_include_directories(sim_mavlink_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_link_libraries(sim_mavlink_test PRIVATE aloft aloft_mavlink aloft_mavlink_link
                                       aloft_lcmtypes aloft_bus aloft_options GTest::gtest_main
                                       Threads::Threads)
add_dependencies(sim_mavlink_test aloft-sim)
set(sim_mavlink_work ${CMAKE_CURRENT_BINARY_DIR}/sim-mavlink-output)
file(MAKE_DIRECTORY ${sim_mavlink_work})
target_compile_definitions(sim_mavlink_test PRIVATE
  ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SIM_MAVLINK_WORK_DIR="${sim_mavlink_work}"
  ALOFT_SIM_PATH="$<TARGET_FILE:aloft-sim>")
gtest_discover_tests(sim_mavlink_test TEST_PREFIX sim_mavlink_
                     PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 120)
