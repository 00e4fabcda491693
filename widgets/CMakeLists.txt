# Reusable Qt viewers. Each reads plain result structs from the core; none calls
# into the algorithms.
file(GLOB _w_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(gw_widgets STATIC ${_w_srcs})
target_include_directories(gw_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gw_widgets PUBLIC gw::core Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
target_precompile_headers(gw_widgets PRIVATE <QtWidgets> <opencv2/core.hpp> <opencv2/imgproc.hpp>)
gw_unity_sources(gw_widgets)
set_target_properties(gw_widgets PROPERTIES AUTOMOC ON)
target_compile_options(gw_widgets PRIVATE -Wall -Wextra)
# A header added later (found by the glob) must re-run AUTOMOC in an existing build dir.
set_property(TARGET gw_widgets APPEND PROPERTY AUTOGEN_TARGET_DEPENDS ${_w_srcs})
