# Every source of the folder (a new controller law joins without editing this file:
# docs/architecture.md, "The controller family").
file(GLOB control_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ehagp_add_piece(control
  SOURCES ${control_sources}
  DEPS ehagp_common ehagp_plant ehagp_estimate ehagp_gp)
