# Tests of the rig piece (datagram, protection, the controller's end of a session on
# loopback, statistics) and the hardware-in-the-loop sessions.
ehagp_add_test(rig_datagram_test datagram_test.cpp protection_test.cpp controller_link_test.cpp latency_stats_test.cpp)
target_link_libraries(rig_datagram_test PRIVATE ehagp_rig)

# Two real-time processes on loopback (about 14 s of wall time): run alone, so
# the rest of the suite does not load the 2 cores while they keep their deadlines.
# The controller process is examples/rig_loop. rig_protection_test: each protection
# tripping on rig-sim, the session binding, every exit path of rig_loop.
# rig_control_test: `ehagp rig-control` on rig-sim (the run folder, a tuned file, a
# trip, Ctrl-C, the identification experiment). End to end (the CLI's rig-sim and
# rig_loop): labelled long, like ehagp_add_test(... LONG ...).
if(EHAGP_BUILD_EXAMPLES AND EHAGP_LONG_TESTS)
  foreach(name rig_hil_test rig_protection_test rig_control_test)
    if(name STREQUAL "rig_hil_test")
      set(source hil_session_test.cpp)
    elseif(name STREQUAL "rig_protection_test")
      set(source rig_protection_test.cpp)
    else()
      set(source rig_control_test.cpp)
    endif()
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ehagp_rig ehagp_scenario ehagp_io nlohmann_json::nlohmann_json GTest::gtest
                                          GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      EHAGP_CLI_PATH="${CMAKE_BINARY_DIR}/bin/ehagp" EHAGP_RIG_LOOP_PATH="${CMAKE_BINARY_DIR}/bin/rig_loop"
      EHAGP_RIG_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" EHAGP_DAQ_PEER_PATH="${CMAKE_BINARY_DIR}/bin/daq_peer")
    add_dependencies(${name} ehagp_cli rig_loop daq_peer)
    ehagp_use_test_pch(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS long)
  endforeach()
endif()
if(EHAGP_BUILD_EXAMPLES)
  # Issue 23 item 4: the rig controller process links control + rig + record only.
  add_test(NAME rig_loop_links_control_rig_record_only
           COMMAND ${CMAKE_COMMAND} -DRIG_LOOP=$<TARGET_FILE:rig_loop>
                   -DLINK_TXT=${CMAKE_BINARY_DIR}/examples/CMakeFiles/rig_loop.dir/link.txt
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/rig_loop_links.cmake)
endif()
