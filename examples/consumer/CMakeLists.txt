# A project outside ehagp that uses the installed package:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<prefix of make install>
#   cmake --build build/consumer && build/consumer/consumer
# It needs Eigen and ehagp::control, nothing else (no SUNDIALS, toml++ or CLI11).
cmake_minimum_required(VERSION 3.25)
project(ehagp_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT EHAGP_CONSUMER_COMPONENTS)
  find_package(ehagp 0.2 CONFIG REQUIRED)
else()  # -DEHAGP_CONSUMER_COMPONENTS=control,sim (tests/package: a component whose packages are hidden)
  string(REPLACE "," ";" components "${EHAGP_CONSUMER_COMPONENTS}")
  find_package(ehagp 0.2 CONFIG REQUIRED COMPONENTS ${components})
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ehagp::control)
