# Issue 14: the installed package as a user gets it (tests/package/package_test.cmake).
# package_install puts `cmake --install` into a fresh prefix under this build directory;
# package_consumer builds and runs examples/consumer against it with find_package;
# package_control_only builds the consumer with SUNDIALS, toml++ and CLI11 hidden and
# checks its link line, symbols and shared libraries for them.
set(pkg_args -DEHAGP_BUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
             -DCONSUMER_SOURCE=${PROJECT_SOURCE_DIR}/examples/consumer -DWORK=${CMAKE_CURRENT_BINARY_DIR}
             -DCXX=${CMAKE_CXX_COMPILER})
add_test(NAME package_install COMMAND ${CMAKE_COMMAND} ${pkg_args} -DMODE=install -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
add_test(NAME package_consumer COMMAND ${CMAKE_COMMAND} ${pkg_args} -DMODE=consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
add_test(NAME package_control_only COMMAND ${CMAKE_COMMAND} ${pkg_args} -DMODE=control-only -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP ehagp_package TIMEOUT 300)
set_tests_properties(package_consumer package_control_only PROPERTIES FIXTURES_REQUIRED ehagp_package TIMEOUT 600)

# The README's rig snippet, compiled as examples/rig_minimal.cpp, runs.
if(EHAGP_BUILD_EXAMPLES)
  add_test(NAME rig_minimal_runs COMMAND rig_minimal 20)
  set_tests_properties(rig_minimal_runs PROPERTIES PASS_REGULAR_EXPRESSION "rig_minimal: 20 ticks at 100 Hz")
  add_test(NAME rig_minimal_bad_argument COMMAND rig_minimal 0)
  set_tests_properties(rig_minimal_bad_argument PROPERTIES WILL_FAIL TRUE)
endif()
