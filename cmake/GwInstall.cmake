# install() rules for what is not a target (the targets install themselves where they are
# built: app/*/CMakeLists.txt, core/common for the plugins, app/python), the man pages and
# the Debian package (cpack -G DEB). Layout: cmake/GwLayout.cmake.

# Samples (scenes, images, calibration, the ROS 2 message package, the DDS config) and the
# resources read at run time (the guided demo's steps; the icons are compiled in).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/samples/ DESTINATION ${GW_INSTALL_DATA_SUBDIR}/samples
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/resources/guided_demo.json DESTINATION ${GW_INSTALL_DATA_SUBDIR}/resources
        COMPONENT runtime)
# The manual (docs/*.md and its figures): the workbench's user guide links to its pages, found
# beside the resources (app/workbench/help_windows.cpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${GW_INSTALL_DATA_SUBDIR}/docs COMPONENT runtime)

# The menu entry, its icon and the .gwsession file type (shared-mime-info and
# desktop-file-utils refresh their caches through dpkg triggers: no maintainer scripts).
install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/grasp-workbench.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/grasp-workbench-mime.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME grasp-workbench.xml COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/app.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps RENAME grasp-workbench.png
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/app.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/mimetypes
        RENAME application-x-grasp-workbench-session.png COMPONENT runtime)

# Man pages: help2man from each program's --help and --version, with the sections of
# resources/man/<program>.h2m; gzip -n (no time stamp) as Debian installs them.
find_program(GW_HELP2MAN help2man)
find_program(GW_GZIP gzip)
if(GW_HELP2MAN AND GW_GZIP)
  set(_man_programs grasp-cli)
  if(TARGET grasp-workbench)
    list(APPEND _man_programs grasp-workbench)
  endif()
  if(TARGET grasp-robot)
    list(APPEND _man_programs grasp-robot)
  endif()
  set(_man_pages)
  foreach(_p ${_man_programs})
    set(_page ${PROJECT_BINARY_DIR}/man/${_p}.1)
    set(_h2m ${PROJECT_SOURCE_DIR}/resources/man/${_p}.h2m)
    # Run by name from PATH so that the usage lines show "grasp-cli", not the build path.
    add_custom_command(OUTPUT ${_page}.gz
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen "PATH=$<TARGET_FILE_DIR:${_p}>:$ENV{PATH}"
              ${GW_HELP2MAN} --no-info --section=1 --include=${_h2m}
              --version-string=${PROJECT_VERSION} --output=${_page} ${_p}
      COMMAND ${GW_GZIP} -9nf ${_page}
      DEPENDS ${_p} ${_h2m} VERBATIM)
    list(APPEND _man_pages ${_page}.gz)
  endforeach()
  add_custom_target(gw_man_pages ALL DEPENDS ${_man_pages})
  install(FILES ${_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
else()
  message(STATUS "help2man or gzip not found: no man pages (cmake/scripts/setup-deps.sh installs help2man)")
endif()

# `cmake --install` and cpack install what is built (cmake --build first): cpack's preinstall
# step does not build the whole tree (tests and benchmarks) on its own.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

# cpack -G DEB: grasp-workbench_<version>_amd64.deb. The dependencies are the Debian packages
# of the shared libraries the programs and plugins link (dpkg-shlibdeps); the Python module
# links no libpython, so the interpreter and NumPy are named by hand.
set(CPACK_PACKAGE_NAME grasp-workbench)
set(CPACK_PACKAGE_VENDOR "Grasp Workbench")
set(CPACK_PACKAGE_CONTACT "Grasp Workbench maintainers <grasp-workbench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Vision-guided planar grasping workbench (Recatala 2003)")
# One string (several quoted arguments would make a list, its ";" written into the control file).
set(CPACK_PACKAGE_DESCRIPTION
    "Determination, tracking and execution of planar grasps from images: the Qt workbench, the \
grasp-cli command line, the DDS robot (grasp-robot), the Python module grasp_workbench, \
samples and the ROS 2 message package.")
set(CPACK_PACKAGE_INSTALL_DIRECTORY grasp-workbench)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # debug line tables hold the build's paths
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # <name>_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "shared-mime-info, desktop-file-utils, hicolor-icon-theme")
if(TARGET _native)  # the Python module; Dask only for grasp_workbench.distributed (imported on use)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
  # Suggested, not recommended: apt installs recommendations by default, and Dask's own
  # (pandas, numba, LLVM) would add about 3 GB to a plain install.
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-matplotlib, python3-dask, python3-distributed")
endif()
set(CPACK_GENERATOR DEB)
include(CPack)
