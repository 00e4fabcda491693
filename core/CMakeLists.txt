# One folder per pipeline stage; each builds the static library gw::<stage>.
# Order matters only for dependencies.
add_subdirectory(common)
add_subdirectory(security)  # DDS Security keystores (OpenSSL)
add_subdirectory(camera)
add_subdirectory(architecture)
add_subdirectory(perception)
add_subdirectory(grasp)
add_subdirectory(execution)
add_subdirectory(polygon)
add_subdirectory(bspline)
add_subdirectory(simulation)
add_subdirectory(sources)
add_subdirectory(tracking)
add_subdirectory(target)
add_subdirectory(control)
add_subdirectory(pipeline)
add_subdirectory(evaluation)
# Remote transmission (thesis 3.1.2, fig. 3.4) over Cyclone DDS, only when it is installed.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  add_subdirectory(middleware)
  set(GW_HAVE_DDS ON PARENT_SCOPE)
else()
  message(STATUS "Cyclone DDS not found: core/middleware, grasp-robot and the DDS tests are not built")
endif()

# Everything the core offers, for the CLI and the GUI.
add_library(gw_core INTERFACE)
add_library(gw::core ALIAS gw_core)
target_link_libraries(gw_core INTERFACE gw::evaluation gw::pipeline gw::simulation gw::sources gw::tracking
  gw::target gw::control gw::polygon gw::bspline gw::execution gw::grasp gw::perception gw::camera gw::architecture gw::security gw::common)
