# gw_core_module(NAME DEPS dep1 dep2 ...)
# Builds every .cpp of the calling folder into the static library gw_<NAME>
# (alias gw::<NAME>). The folder's headers are included as "<NAME>/file.hpp"
# from the core/ root. Core modules must not depend on Qt.
function(gw_core_module NAME)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB _hdrs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
  set(_deps)
  foreach(d ${ARG_DEPS})
    list(APPEND _deps gw::${d})
  endforeach()
  if(NOT _srcs)
    # A stage with headers only (or not written yet).
    add_library(gw_${NAME} INTERFACE)
    add_library(gw::${NAME} ALIAS gw_${NAME})
    target_include_directories(gw_${NAME} INTERFACE ${PROJECT_SOURCE_DIR}/core)
    target_link_libraries(gw_${NAME} INTERFACE ${_deps} ${GW_OPENCV_LIBS} Eigen3::Eigen nlohmann_json::nlohmann_json)
    return()
  endif()
  add_library(gw_${NAME} STATIC ${_srcs} ${_hdrs})
  add_library(gw::${NAME} ALIAS gw_${NAME})
  target_include_directories(gw_${NAME} PUBLIC ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(gw_${NAME} PUBLIC ${_deps} ${GW_OPENCV_LIBS} Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_compile_options(gw_${NAME} PRIVATE -Wall -Wextra -Wpedantic)
  if(NOT NAME STREQUAL "common")
    target_precompile_headers(gw_${NAME} REUSE_FROM gw_common)
  endif()
  gw_unity_sources(gw_${NAME})
endfunction()

# gw_test_folder(NAME LIBS lib1 ...): every .cpp in tests/NAME/ becomes part of
# the GoogleTest executable gw_test_NAME, registered with CTest.
function(gw_test_folder NAME)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${NAME}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  add_executable(gw_test_${NAME} ${_srcs})
  target_link_libraries(gw_test_${NAME} PRIVATE ${ARG_LIBS} gw_test_support GTest::gtest GTest::gtest_main)
  target_precompile_headers(gw_test_${NAME} REUSE_FROM gw_test_support)
  gw_unity_sources(gw_test_${NAME})
  gw_register_gtests(gw_test_${NAME}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;GW_SHARED_DATA=${GW_SHARED_DATA};GW_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# gw_register_gtests(TARGET [ENVIRONMENT v1 ...]): the GoogleTest executable TARGET in CTest.
# GW_TEST_SHARDS = 0: every test of it is a CTest test of its own, in a process of its own
# (gtest_discover_tests; the README's test command). GW_TEST_SHARDS = N > 0: the executable is
# N CTest tests TARGET/shard_I, each running every N-th of its tests in one process
# (GoogleTest's GTEST_TOTAL_SHARDS / GTEST_SHARD_INDEX; which tests: GTEST_FILTER from the
# caller's environment). The sanitizer suite runs so (cmake/scripts/run-sanitizer-tests.sh): an
# instrumented process takes ~0.3 s CPU to start, ~1300 starts were a third of its test time.
set(GW_TEST_SHARDS 0 CACHE STRING "CTest tests per GoogleTest executable (0 = one per test)")
function(gw_register_gtests TARGET)
  cmake_parse_arguments(ARG "" "" "ENVIRONMENT" ${ARGN})
  if(GW_TEST_SHARDS GREATER 0)
    math(EXPR _last "${GW_TEST_SHARDS} - 1")
    foreach(_i RANGE ${_last})
      add_test(NAME ${TARGET}/shard_${_i} COMMAND ${TARGET})
      set_tests_properties(${TARGET}/shard_${_i} PROPERTIES ENVIRONMENT
        "${ARG_ENVIRONMENT};GTEST_TOTAL_SHARDS=${GW_TEST_SHARDS};GTEST_SHARD_INDEX=${_i}")
    endforeach()
  else()
    if(ARG_ENVIRONMENT)
      gtest_discover_tests(${TARGET} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${ARG_ENVIRONMENT}")
    else()
      gtest_discover_tests(${TARGET} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endfunction()

# gw_unity_sources(TARGET): compile TARGET's sources in batches of GW_UNITY_BATCH files
# (one translation unit each; 0 = off): every library and executable of the project. Parsing
# the shared headers (OpenCV, Eigen, JSON, GoogleTest, Qt) is most of each file's compile time
# (docs/performance.md, "CI time"). Names in a file's anonymous namespace must then be unique
# in its folder (a clash is a compile error).
set(GW_UNITY_BATCH 6 CACHE STRING "Sources per unity translation unit (0 = no unity build)")
function(gw_unity_sources TARGET)
  if(GW_UNITY_BATCH GREATER 0)
    set_target_properties(${TARGET} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${GW_UNITY_BATCH})
  endif()
endfunction()
