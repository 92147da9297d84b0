# Tests of the rig piece (datagram, statistics) and the hardware-in-the-loop session.
ehagp_add_test(rig_datagram_test datagram_test.cpp latency_stats_test.cpp)
target_link_libraries(rig_datagram_test PRIVATE ehagp_rig)

# Two real-time processes on loopback (about 14 s of wall time): run alone, so
# the rest of the suite does not load the 2 cores while they keep their deadlines.
# The controller process is examples/rig_loop.
if(EHAGP_BUILD_EXAMPLES)
  add_executable(rig_hil_test hil_session_test.cpp)
  target_link_libraries(rig_hil_test PRIVATE ehagp_rig ehagp_scenario GTest::gtest GTest::gtest_main)
  target_compile_definitions(rig_hil_test PRIVATE
    EHAGP_CLI_PATH="${CMAKE_BINARY_DIR}/bin/ehagp" EHAGP_RIG_LOOP_PATH="${CMAKE_BINARY_DIR}/bin/rig_loop")
  add_dependencies(rig_hil_test ehagp_cli rig_loop)
  gtest_discover_tests(rig_hil_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endif()
