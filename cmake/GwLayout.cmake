# The install layout, one place for the install() rules (cmake/GwInstall.cmake) and the
# programs (core/common/install_layout.hpp reads it from the generated gw_version.hpp).
# Paths are relative to the prefix; the programs find the prefix relative to themselves.
include(GNUInstallDirs)
set(GW_INSTALL_DATA_SUBDIR "${CMAKE_INSTALL_DATADIR}/grasp-workbench")
set(GW_INSTALL_PLUGIN_SUBDIR "lib/grasp-workbench/plugins")
# Debian's Python path for modules of any prefix (/usr/lib/python3/dist-packages).
set(GW_INSTALL_PYTHON_SUBDIR "lib/python3/dist-packages")

set(GW_GENERATED_DIR "${PROJECT_BINARY_DIR}/generated")
configure_file(${PROJECT_SOURCE_DIR}/cmake/templates/gw_version.hpp.in ${GW_GENERATED_DIR}/gw_version.hpp @ONLY)

# The build tree has the installed tree's shape for what the programs read at run time:
# build/share/grasp-workbench/{samples,resources,docs} link to the source tree (edits show at
# once), the plugins are written to build/lib/grasp-workbench/plugins (core/common).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/${GW_INSTALL_DATA_SUBDIR})
foreach(_d samples resources docs)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_d} ${PROJECT_BINARY_DIR}/${GW_INSTALL_DATA_SUBDIR}/${_d} SYMBOLIC)
endforeach()
