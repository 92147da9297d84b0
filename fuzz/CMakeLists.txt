# libFuzzer targets (issue 6). Enabled by -DEHAGP_BUILD_FUZZERS=ON with clang
# (the `fuzz` preset); run them with scripts/fuzz.sh. The library pieces are
# compiled with -fsanitize=fuzzer-no-link,address,undefined by the preset's
# CMAKE_CXX_FLAGS; only the fuzz executables link the libFuzzer driver.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EHAGP_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "or use `cmake --preset fuzz`")
endif()

foreach(target fuzz_config fuzz_voltage_csv fuzz_sweep_spec fuzz_run_log fuzz_datagram)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ehagp_sweep ehagp_io ehagp_sim ehagp_plant ehagp_rig)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
