# The installable CMake package (issue 14): find_package(ehagp 0.2 CONFIG) with the
# namespaced targets ehagp::<piece>. Each piece belongs to one package component, and
# each component is one export file with its own external packages, so a consumer of
# ehagp::control needs Eigen and nothing else (cmake/ehagpConfig.cmake.in loads them).
#
#   component   pieces                          external packages
#   control     common plant estimate gp control  Eigen3
#               record (tick record, log.csv writer)
#               rig (the UDP rig link)          POSIX only
#   sim         integrate sim                   SUNDIALS (cvode, nvecserial)
#   scenario    scenario
#   io          io                              tomlplusplus
#   sweep       sweep
#   ident       ident (identification), tune (ehagp tune's search: its quality gate reads ident)  Ceres
#   ehagp       ehagp (everything), cli (the ehagp program)

include(CMakePackageConfigHelpers)

set(EHAGP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ehagp)
set(EHAGP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/ehagp)
set(ehagp_package_components control sim scenario io sweep ident ehagp)

# The component of a piece (the table above).
function(ehagp_component_of piece out)
  if(piece IN_LIST ehagp_package_components)
    set(${out} ${piece} PARENT_SCOPE)
  elseif(piece MATCHES "^(common|plant|estimate|gp|record|rig)$")
    set(${out} control PARENT_SCOPE)
  elseif(piece STREQUAL "integrate")
    set(${out} sim PARENT_SCOPE)
  elseif(piece STREQUAL "tune")
    set(${out} ident PARENT_SCOPE)
  else()
    message(FATAL_ERROR "ehagp_component_of: piece '${piece}' is in no package component (cmake/ehagp_package.cmake)")
  endif()
endfunction()

# Installs the library of a piece (target ehagp_<piece>, or `ehagp` itself) as ehagp::<piece>.
function(ehagp_install_piece piece)
  ehagp_component_of(${piece} component)
  set(target ehagp_${piece})
  if(piece STREQUAL "ehagp")
    set(target ehagp)
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${piece})
  install(TARGETS ${target} EXPORT ehagp-${component}-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# Headers, the CLI, docs, configs, the Python tools, the examples' sources, the export
# files, ehagpConfig.cmake and its version file. Called once, after every target exists.
function(ehagp_install_package)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ehagp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_target_properties(ehagp_cli PROPERTIES EXPORT_NAME cli)
  install(TARGETS ehagp_cli EXPORT ehagp-ehagp-targets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs DESTINATION ${EHAGP_INSTALL_DATADIR})
  file(GLOB tools CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/*.py ${PROJECT_SOURCE_DIR}/tools/*.sh)
  install(PROGRAMS ${tools} DESTINATION ${EHAGP_INSTALL_DATADIR}/tools)

  foreach(component ${ehagp_package_components})
    install(EXPORT ehagp-${component}-targets NAMESPACE ehagp:: DESTINATION ${EHAGP_INSTALL_CMAKEDIR})
  endforeach()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ehagpConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/ehagpConfig.cmake
                                INSTALL_DESTINATION ${EHAGP_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/ehagpConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/ehagpConfig.cmake ${PROJECT_BINARY_DIR}/ehagpConfigVersion.cmake
          DESTINATION ${EHAGP_INSTALL_CMAKEDIR})
endfunction()
