# cmake -DMODE=install|consumer|control-only -DEHAGP_BUILD_DIR=... -DPREFIX=... -DCONSUMER_SOURCE=...
#       -DWORK=... -DCXX=... -P package_test.cmake   (tests/package/CMakeLists.txt)

# run(<name> <command>...): runs the command, keeps its output in out_<name>; fails on a non-zero exit.
function(run name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out_${name} "${out}${err}" PARENT_SCOPE)
endfunction()

# configure(<build dir> <extra cmake args>...): the consumer against PREFIX only.
function(configure_consumer dir)
  file(REMOVE_RECURSE ${dir})
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${dir} -DCMAKE_BUILD_TYPE=Release
                          -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${PREFIX} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(configure_rc ${rc} PARENT_SCOPE)
  set(configure_out "${out}${err}" PARENT_SCOPE)
endfunction()

set(hidden -DCMAKE_DISABLE_FIND_PACKAGE_SUNDIALS=ON -DCMAKE_DISABLE_FIND_PACKAGE_tomlplusplus=ON
           -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON)

if(MODE STREQUAL "install")
  file(REMOVE_RECURSE ${PREFIX})
  run(install ${CMAKE_COMMAND} --install ${EHAGP_BUILD_DIR} --prefix ${PREFIX})
  foreach(f lib/cmake/ehagp/ehagpConfig.cmake lib/cmake/ehagp/ehagpConfigVersion.cmake
            lib/cmake/ehagp/ehagp-control-targets.cmake lib/libehagp_control.a include/ehagp/control/controller.hpp
            bin/ehagp share/ehagp/tools/plot_figures.py share/doc/ehagp/README.md)
    if(NOT EXISTS ${PREFIX}/${f})
      message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
    endif()
  endforeach()

elseif(MODE STREQUAL "consumer")
  configure_consumer(${WORK}/consumer)
  if(NOT configure_rc EQUAL 0)
    message(FATAL_ERROR "configuring the consumer failed:\n${configure_out}")
  endif()
  run(build ${CMAKE_COMMAND} --build ${WORK}/consumer)
  # The installed CLI runs the same 10 s through sim/'s loop: the consumer's RMS must match it.
  file(REMOVE_RECURSE ${WORK}/run10)
  run(cli ${PREFIX}/bin/ehagp run --scenario cobem2019-tuned --set simulation.duration_s=10 --out ${WORK}/run10)
  file(READ ${WORK}/run10/metrics.json metrics)
  if(NOT metrics MATCHES "\"rms_error_m\": ([0-9.e+-]+)")
    message(FATAL_ERROR "no rms_error_m in ${WORK}/run10/metrics.json:\n${metrics}")
  endif()
  run(consumer ${WORK}/consumer/consumer ${CMAKE_MATCH_1})
  message(STATUS "${out_consumer}")
  # Any other major version is refused (SameMajorVersion).
  file(REMOVE_RECURSE ${WORK}/consumer-v1)
  file(WRITE ${WORK}/consumer-v1/CMakeLists.txt
       "cmake_minimum_required(VERSION 3.25)\nproject(v1 LANGUAGES CXX)\nfind_package(ehagp 1.0 CONFIG REQUIRED)\n")
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK}/consumer-v1 -B ${WORK}/consumer-v1/build
                          -DCMAKE_PREFIX_PATH=${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "0\\.2\\.0")
    message(FATAL_ERROR "find_package(ehagp 1.0) should fail naming the installed 0.2.0:\n${err}")
  endif()

elseif(MODE STREQUAL "control-only")
  # With SUNDIALS, toml++ and CLI11 unfindable, ehagp::control still configures, links and runs ...
  configure_consumer(${WORK}/consumer-control-only ${hidden})
  if(NOT configure_rc EQUAL 0)
    message(FATAL_ERROR "the consumer of ehagp::control needs a hidden package:\n${configure_out}")
  endif()
  run(build ${CMAKE_COMMAND} --build ${WORK}/consumer-control-only --verbose)
  run(consumer ${WORK}/consumer-control-only/consumer)
  # ... its link line names none of them ...
  file(READ ${WORK}/consumer-control-only/CMakeFiles/consumer.dir/link.txt link_line)
  if(link_line MATCHES "[Ss][Uu][Nn][Dd][Ii][Aa][Ll][Ss]|toml|CLI11|ehagp_(integrate|sim|scenario|io|sweep)")
    message(FATAL_ERROR "the consumer's link line names ${CMAKE_MATCH_0}:\n${link_line}")
  endif()
  if(NOT link_line MATCHES "libehagp_control\\.a")
    message(FATAL_ERROR "the consumer's link line does not name libehagp_control.a:\n${link_line}")
  endif()
  # ... nor do its symbols or its shared libraries.
  run(nm nm -C ${WORK}/consumer-control-only/consumer)
  if(out_nm MATCHES "CVode[A-Za-z]*|N_V[A-Za-z]*|toml::|CLI::")
    message(FATAL_ERROR "the consumer holds the symbol ${CMAKE_MATCH_0}")
  endif()
  run(ldd ldd ${WORK}/consumer-control-only/consumer)
  if(out_ldd MATCHES "sundials|toml")
    message(FATAL_ERROR "the consumer loads ${CMAKE_MATCH_0}:\n${out_ldd}")
  endif()
  # The hiding works: asking for the sim component now fails, naming SUNDIALS.
  configure_consumer(${WORK}/consumer-sim-hidden ${hidden} -DEHAGP_CONSUMER_COMPONENTS=sim)
  if(configure_rc EQUAL 0 OR NOT configure_out MATCHES "component sim needs SUNDIALS")
    message(FATAL_ERROR "find_package(ehagp COMPONENTS sim) with SUNDIALS hidden should fail naming it:\n${configure_out}")
  endif()
  message(STATUS "ehagp::control: configured, linked and ran with SUNDIALS, toml++ and CLI11 hidden; "
                 "link line: ${link_line}")
else()
  message(FATAL_ERROR "MODE must be install, consumer or control-only, not '${MODE}'")
endif()
