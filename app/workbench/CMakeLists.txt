# The workbench shell: session, undo stack, main window assembling the docks.
file(GLOB _a_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(FILTER _a_srcs EXCLUDE REGEX ".*/main\\.cpp$")
add_library(gw_workbench_lib STATIC ${_a_srcs} ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
set_target_properties(gw_workbench_lib PROPERTIES AUTORCC ON AUTOMOC ON)
target_include_directories(gw_workbench_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gw_workbench_lib PUBLIC gw_widgets)  # images through core/common/image_file.hpp
# gw_widgets' precompiled header (Qt Widgets, OpenCV; the same flags): one Qt header parse less.
target_precompile_headers(gw_workbench_lib REUSE_FROM gw_widgets)
gw_unity_sources(gw_workbench_lib)
target_compile_options(gw_workbench_lib PRIVATE -Wall -Wextra)
add_executable(grasp-workbench main.cpp)
target_link_libraries(grasp-workbench PRIVATE gw_workbench_lib)
target_compile_options(grasp-workbench PRIVATE -Wall -Wextra)
# Samples and resources are found relative to the program (core/common/install_layout.hpp).
install(TARGETS grasp-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# A header added later (found by the glob) must re-run AUTOMOC in an existing build dir.
set_property(TARGET gw_workbench_lib APPEND PROPERTY AUTOGEN_TARGET_DEPENDS ${_a_srcs})
if(GW_HAVE_DDS)  # dds: frame sources, Robot > DDS (core/middleware)
  target_link_libraries(gw_workbench_lib PUBLIC gw::middleware)
  target_compile_definitions(gw_workbench_lib PUBLIC GW_HAVE_DDS)
endif()
