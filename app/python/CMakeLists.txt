# The Python package grasp_workbench: the native module _native (pybind11) beside the pure
# Python part (grasp_workbench/*.py: typed records). In the build tree the package is
# build/app/python/grasp_workbench (PYTHONPATH=build/app/python), its .py files linked to
# the source tree; installed under lib/python3/dist-packages (Debian's path).
# NO_EXTRAS: no link-time optimisation (the core libraries are not LTO objects anyway).
pybind11_add_module(_native MODULE NO_EXTRAS module.cpp image_calls.cpp run_calls.cpp eval_calls.cpp
  sweep_calls.cpp execute_call.cpp numpy_image.cpp py_json.cpp py_support.cpp)
target_link_libraries(_native PRIVATE gw_cli_shared gw::core)
target_compile_options(_native PRIVATE -Wall -Wextra)
gw_unity_sources(_native)
set(_pkg_dir ${CMAKE_CURRENT_BINARY_DIR}/grasp_workbench)
set_target_properties(_native PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_pkg_dir})
file(GLOB _py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/grasp_workbench/*.py)
file(MAKE_DIRECTORY ${_pkg_dir})
foreach(_f ${_py_files})
  get_filename_component(_n ${_f} NAME)
  file(CREATE_LINK ${_f} ${_pkg_dir}/${_n} SYMBOLIC)
endforeach()
set(GW_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
install(TARGETS _native LIBRARY DESTINATION ${GW_INSTALL_PYTHON_SUBDIR}/grasp_workbench COMPONENT runtime)
install(FILES ${_py_files} DESTINATION ${GW_INSTALL_PYTHON_SUBDIR}/grasp_workbench COMPONENT runtime)
