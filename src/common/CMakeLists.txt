# The build's version and git describe, fixed when CMake configures (build_info.hpp).
execute_process(COMMAND git describe --always --dirty
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE EHAGP_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE git_result ERROR_QUIET)
if(NOT git_result EQUAL 0 OR EHAGP_GIT_DESCRIBE STREQUAL "")
  set(EHAGP_GIT_DESCRIBE "unknown")
endif()
configure_file(build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)

ehagp_add_piece(common
  SOURCES validate.cpp text.cpp field_spec.cpp field_error.cpp name_table.cpp random.cpp markdown_cell.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
