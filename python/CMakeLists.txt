# The Python module: build/<preset>/python/ehagp/ is an importable package
# (PYTHONPATH=build/release/python), the _ehagp extension beside __init__.py and
# the type stubs. Debian's interpreter explicitly: the python3 on PATH may be another.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "interpreter the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(ehagp_python_dir ${CMAKE_BINARY_DIR}/python/ehagp)
pybind11_add_module(_ehagp
  src/module.cpp src/bind_scenario.cpp src/bind_run.cpp src/bind_controller.cpp src/bind_gp.cpp src/bind_sweep.cpp)
target_link_libraries(_ehagp PRIVATE ehagp)
target_compile_options(_ehagp PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
set_target_properties(_ehagp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ehagp_python_dir})

set(ehagp_python_files __init__.py __init__.pyi _ehagp.pyi _dask_sweep.py py.typed)
foreach(f ${ehagp_python_files})
  add_custom_command(OUTPUT ${ehagp_python_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/ehagp/${f} ${ehagp_python_dir}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ehagp/${f})
  list(APPEND ehagp_python_outputs ${ehagp_python_dir}/${f})
endforeach()
add_custom_target(ehagp_python_package ALL DEPENDS ${ehagp_python_outputs})
add_dependencies(_ehagp ehagp_python_package)

# cmake --install: into the interpreter's site directory, or under the prefix when one is given.
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(EHAGP_PYTHON_INSTALL_DIR ${Python3_SITEARCH} CACHE PATH "where cmake --install puts the ehagp package")
else()
  set(EHAGP_PYTHON_INSTALL_DIR
      ${CMAKE_INSTALL_PREFIX}/lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
      CACHE PATH "where cmake --install puts the ehagp package")
endif()
install(TARGETS _ehagp LIBRARY DESTINATION ${EHAGP_PYTHON_INSTALL_DIR}/ehagp COMPONENT python)
install(FILES ${ehagp_python_outputs} DESTINATION ${EHAGP_PYTHON_INSTALL_DIR}/ehagp COMPONENT python)

if(EHAGP_BUILD_TESTS)
  # The pytest suite (python/tests) against the module just built, and the examples.
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;EHAGP_CLI=${CMAKE_BINARY_DIR}/bin/ehagp;EHAGP_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endif()
