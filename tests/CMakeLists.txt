# Tests mirror core/: one folder per stage, one GoogleTest executable each.
# GW_SHARED_DATA points at ../shared/data; tests that need it skip when absent.
get_filename_component(_gw_shared "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(GW_SHARED_DATA "${_gw_shared}" CACHE PATH "Evaluation data folder (may be absent)")

add_library(gw_test_support STATIC support/test_support.cpp support/test_support.hpp support/build_paths.cpp
  support/gif_reader.cpp support/gif_reader.hpp)
target_include_directories(gw_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gw_test_support PUBLIC gw::core GTest::gtest)
# Fallbacks for the environment (ctest drops all but the first ENVIRONMENT entry).
# Set on one small source file (not the target) so the shared precompiled header stays reusable.
set_source_files_properties(support/build_paths.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  COMPILE_DEFINITIONS "GW_SHARED_DATA_DEFAULT=\"${GW_SHARED_DATA}\";GW_SOURCE_DIR_DEFAULT=\"${PROJECT_SOURCE_DIR}\"")
target_precompile_headers(gw_test_support PRIVATE
  <vector> <string> <memory> <cmath> <opencv2/core.hpp> <opencv2/imgproc.hpp> <Eigen/Dense>
  <nlohmann/json.hpp> <gtest/gtest.h>)

gw_test_folder(common LIBS gw::common)
gw_test_folder(architecture LIBS gw::architecture)
gw_test_folder(perception LIBS gw::perception)
gw_test_folder(grasp LIBS gw::grasp)
gw_test_folder(polygon LIBS gw::polygon)
gw_test_folder(bspline LIBS gw::bspline)
gw_test_folder(camera LIBS gw::camera)
gw_test_folder(simulation LIBS gw::simulation)
gw_test_folder(sources LIBS gw::sources)
gw_test_folder(tracking LIBS gw::tracking)
gw_test_folder(target LIBS gw::target)
gw_test_folder(control LIBS gw::control)
gw_test_folder(pipeline LIBS gw::pipeline)
gw_test_folder(cli LIBS gw::core)
if(GW_BUILD_GUI)
  # GUI tests: Qt offscreen; their own precompiled header (Qt flags differ).
  function(gw_gui_test_folder NAME)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${NAME}/*.cpp)
    if(NOT _srcs)
      return()
    endif()
    add_executable(gw_test_${NAME} ${_srcs})
    target_link_libraries(gw_test_${NAME} PRIVATE ${ARG_LIBS} gw_test_support Qt6::Test GTest::gtest)
    set_target_properties(gw_test_${NAME} PROPERTIES AUTOMOC ON)
    gtest_discover_tests(gw_test_${NAME} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;GW_SHARED_DATA=${GW_SHARED_DATA};GW_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endfunction()
  gw_gui_test_folder(widgets LIBS gw_widgets)
  gw_gui_test_folder(app LIBS gw_workbench_lib)
endif()

if(TARGET gw_test_cli)
  add_dependencies(gw_test_cli grasp-cli)
  target_compile_definitions(gw_test_cli PRIVATE GW_CLI_PATH="$<TARGET_FILE:grasp-cli>")
endif()

# Every C++ file follows .clang-format.
add_test(NAME Style.ClangFormat COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/scripts/check-format.sh)
set_tests_properties(Style.ClangFormat PROPERTIES SKIP_RETURN_CODE 77)

# Each core module includes only the headers of the modules it declares (transitively)
# in core/*/CMakeLists.txt; the second test proves the check catches a violation.
add_test(NAME Structure.CoreIncludes COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/scripts/check-includes.sh)
add_test(NAME Structure.CoreIncludesCatchesViolation
  COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/scripts/check-includes.sh ${CMAKE_CURRENT_SOURCE_DIR}/support/include_check)
set_tests_properties(Structure.CoreIncludesCatchesViolation PROPERTIES
  PASS_REGULAR_EXPRESSION "alpha/a.hpp includes beta/b.hpp but module 'alpha' does not depend on 'beta'")
