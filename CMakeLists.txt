cmake_minimum_required(VERSION 3.25)
project(ehagp VERSION 0.2.0 LANGUAGES CXX)

option(EHAGP_BUILD_TESTS "Build the unit, oracle and closed-loop tests" ON)
option(EHAGP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(EHAGP_BUILD_PYTHON "Build the Python module ehagp (pybind11) into build/<preset>/python/ehagp" ON)
option(EHAGP_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
option(EHAGP_BUILD_EXAMPLES "Build the examples in examples/ (rig programs using ehagp::control)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static pieces are linked into the Python module too
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(GNUInstallDirs)

# Every dependency is a Debian package; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial)
find_package(Ceres REQUIRED)  # identification's output-error fit (src/ident)
find_package(nlohmann_json 3 REQUIRED)

# One static library per piece (src/<piece>/CMakeLists.txt), dependencies in one
# direction (docs/architecture.md); `ehagp` links them all. Each piece is also ehagp::<piece>
# and is installed in the export set of its package component (cmake/ehagp_package.cmake).
# ehagp_add_piece(<piece> SOURCES <files>... DEPS <targets>...)
include(cmake/ehagp_package.cmake)
function(ehagp_add_piece piece)
  cmake_parse_arguments(arg "" "" "SOURCES;DEPS" ${ARGN})
  add_library(ehagp_${piece} STATIC ${arg_SOURCES})
  add_library(ehagp::${piece} ALIAS ehagp_${piece})
  target_include_directories(ehagp_${piece} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(ehagp_${piece} PUBLIC ${arg_DEPS})
  target_compile_options(ehagp_${piece} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  ehagp_install_piece(${piece})
endfunction()

set(ehagp_pieces common plant integrate estimate gp control record sim scenario io sweep tune rig ident)
foreach(piece ${ehagp_pieces})
  add_subdirectory(src/${piece})
endforeach()
add_library(ehagp INTERFACE)
add_library(ehagp::ehagp ALIAS ehagp)
foreach(piece ${ehagp_pieces})
  if(TARGET ehagp_${piece})
    target_link_libraries(ehagp INTERFACE ehagp_${piece})
  endif()
endforeach()
ehagp_install_piece(ehagp)

add_subdirectory(apps/ehagp)
if(EHAGP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
ehagp_install_package()

if(EHAGP_BUILD_TESTS)
  enable_testing()  # before python/ and tests/: their add_test() calls need it
endif()
if(EHAGP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(EHAGP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # ehagp_add_test(<name> [LONG] <sources>...): one GoogleTest binary, discovered by CTest.
  # Link only the pieces the test needs (target_link_libraries after the call) to
  # keep the test building while other pieces are being edited. LONG marks an end-to-end
  # test (the CLI, or closed loops of whole scenarios) with the CTest label `long`; with
  # EHAGP_LONG_TESTS=OFF (the asan preset) it is neither built by default nor registered
  # (docs/reliability.md, "Sanitizers"). Target unit_tests builds every test that is not LONG.
  option(EHAGP_LONG_TESTS "Build and register the tests marked LONG (CTest label long)" ON)
  add_custom_target(unit_tests)
  # The tests' common headers (GoogleTest's, the standard library's they use most) parsed once per
  # tree into a precompiled header that every test target reuses: about 1 s less per test unit
  # (0.74x at -O3, 0.83x in the asan tree), for cold builds such as CI's. Off by default when a
  # compiler launcher is set (ccache: without sloppiness settings it cannot cache a unit that uses
  # a precompiled header, so warm rebuilds would lose more than this gains).
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(ehagp_test_pch_default OFF)
  else()
    set(ehagp_test_pch_default ON)
  endif()
  option(EHAGP_TEST_PCH "Precompile the tests' common headers once (target ehagp_test_pch)" ${ehagp_test_pch_default})
  if(EHAGP_TEST_PCH)
    file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/ehagp_test_pch.cpp CONTENT "int main() { return 0; }\n")  # written when changed
    add_executable(ehagp_test_pch EXCLUDE_FROM_ALL ${CMAKE_BINARY_DIR}/ehagp_test_pch.cpp)
    target_link_libraries(ehagp_test_pch PRIVATE GTest::gtest)
    set_target_properties(ehagp_test_pch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/CMakeFiles)  # not a program of bin/
    target_precompile_headers(ehagp_test_pch PRIVATE <gtest/gtest.h> <algorithm> <cmath> <filesystem> <fstream>
                                                     <numbers> <random> <sstream> <string> <vector>)
  endif()
  # ehagp_use_test_pch(<target>): a test target's units start with those headers.
  function(ehagp_use_test_pch target)
    if(EHAGP_TEST_PCH)
      target_precompile_headers(${target} REUSE_FROM ehagp_test_pch)
    endif()
  endfunction()
  function(ehagp_add_test name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "LONG" "" "")
    add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
    ehagp_use_test_pch(${name})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tests/support/
    target_compile_definitions(${name} PRIVATE
      EHAGP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      EHAGP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
      EHAGP_CLI_PATH="${CMAKE_BINARY_DIR}/bin/ehagp")
    if(NOT arg_LONG)
      add_dependencies(unit_tests ${name})
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
    elseif(EHAGP_LONG_TESTS)
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS long)
    else()
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    endif()
  endfunction()
  foreach(piece plant integrate estimate gp control record sim scenario io sweep tune rig ident integration package)
    add_subdirectory(tests/${piece})
  endforeach()
endif()

if(EHAGP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # Each bench/*.cpp is one benchmark program named after its file.
  file(GLOB bench_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ehagp benchmark::benchmark benchmark::benchmark_main)
  endforeach()
  # bench_gp_v4: bench_gp with its naive baseline (Eigen, inlined into the program) compiled for
  # x86-64-v4 (AVX-512), the instruction set the window's loops use on such a CPU, so that the
  # ratio compares algorithms, not instruction sets (issue 17). It refuses to run on other CPUs.
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=x86-64-v4 EHAGP_HAVE_MARCH_X86_64_V4)
  if(EHAGP_HAVE_MARCH_X86_64_V4)
    add_executable(bench_gp_v4 ${PROJECT_SOURCE_DIR}/bench/bench_gp.cpp)
    target_compile_options(bench_gp_v4 PRIVATE -march=x86-64-v4)
    target_compile_definitions(bench_gp_v4 PRIVATE EHAGP_BENCH_ISA="x86-64-v4")
    target_link_libraries(bench_gp_v4 PRIVATE ehagp benchmark::benchmark benchmark::benchmark_main)
  endif()
endif()

if(EHAGP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
