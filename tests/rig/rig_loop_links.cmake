# cmake -DRIG_LOOP=<bin/rig_loop> -DLINK_TXT=<its link.txt> -P rig_loop_links.cmake
# The rig controller process (examples/rig_loop.cpp) links control + rig + record
# only (issue 23 item 4): its link line names no other ehagp piece and none of
# toml++, SUNDIALS, Ceres, CLI11; ldd lists none of them.
file(READ ${LINK_TXT} link_line)
if(link_line MATCHES "[Ss][Uu][Nn][Dd][Ii][Aa][Ll][Ss]|toml|[Cc]eres|CLI11|ehagp_(integrate|sim|scenario|io|sweep|tune|ident)")
  message(FATAL_ERROR "rig_loop's link line names ${CMAKE_MATCH_0}:\n${link_line}")
endif()
foreach(piece control rig record)
  if(NOT link_line MATCHES "libehagp_${piece}\\.a")
    message(FATAL_ERROR "rig_loop's link line does not name libehagp_${piece}.a:\n${link_line}")
  endif()
endforeach()
execute_process(COMMAND ldd ${RIG_LOOP} RESULT_VARIABLE rc OUTPUT_VARIABLE ldd_out ERROR_VARIABLE ldd_err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd ${RIG_LOOP} failed: ${ldd_err}")
endif()
if(ldd_out MATCHES "sundials|toml|ceres|glog|gflags|CLI")
  message(FATAL_ERROR "rig_loop loads ${CMAKE_MATCH_0}:\n${ldd_out}")
endif()
message(STATUS "rig_loop loads:\n${ldd_out}")
