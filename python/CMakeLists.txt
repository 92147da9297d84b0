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

# cmake --install: into the site directory of /usr/bin/python3 (Python3_SITEARCH) under the
# default prefix /usr/local; under any other prefix (cmake --install --prefix DIR, or
# -DCMAKE_INSTALL_PREFIX=DIR) into DIR/lib/python3.X/site-packages (then PYTHONPATH=that).
# Decided at install time, when --prefix is known. DESTDIR is honoured either way.
set(ehagp_prefix_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
list(TRANSFORM ehagp_python_outputs PREPEND "\"" OUTPUT_VARIABLE ehagp_quoted)
list(TRANSFORM ehagp_quoted APPEND "\"")
list(JOIN ehagp_quoted " " ehagp_quoted)
install(CODE "
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr/local\")
    set(ehagp_site \"${Python3_SITEARCH}\")
  else()
    set(ehagp_site \"\${CMAKE_INSTALL_PREFIX}/${ehagp_prefix_dir}\")
  endif()
  file(INSTALL DESTINATION \"\${ehagp_site}/ehagp\" TYPE FILE FILES \"$<TARGET_FILE:_ehagp>\" ${ehagp_quoted})
" COMPONENT python)

if(EHAGP_BUILD_TESTS)
  # The pytest suite (python/tests) against the module just built, and the examples.
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;EHAGP_BUILD_DIR=${CMAKE_BINARY_DIR};EHAGP_CLI=${CMAKE_BINARY_DIR}/bin/ehagp;EHAGP_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endif()
