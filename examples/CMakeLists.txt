# Programs that use the controller as a rig would: they link ehagp::control only.
# rig_minimal: the README's "Using the controller on a rig" as a whole program.
add_executable(rig_minimal rig_minimal.cpp)
target_link_libraries(rig_minimal PRIVATE ehagp::control)
target_compile_options(rig_minimal PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
install(TARGETS rig_minimal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
