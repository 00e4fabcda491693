# Tests mirror core/: one folder per stage, one GoogleTest executable each.
# GW_SHARED_DATA points at ../shared/data; tests that need it skip when absent.
get_filename_component(_gw_shared "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(GW_SHARED_DATA "${_gw_shared}" CACHE PATH "Evaluation data folder (may be absent)")

add_library(gw_test_support STATIC support/test_support.cpp support/test_support.hpp support/build_paths.cpp
  support/gif_reader.cpp support/gif_reader.hpp
  support/program_run.cpp support/program_run.hpp
  support/jacquard_synthetic.cpp support/jacquard_synthetic.hpp
  support/floor_scene.cpp support/floor_scene.hpp)
target_include_directories(gw_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gw_test_support PUBLIC gw::core GTest::gtest opencv_imgcodecs)  # tests write images directly
# Fallbacks for the environment (ctest drops all but the first ENVIRONMENT entry).
# Set on one small source file (not the target) so the shared precompiled header stays reusable.
set_source_files_properties(support/build_paths.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  COMPILE_DEFINITIONS "GW_SHARED_DATA_DEFAULT=\"${GW_SHARED_DATA}\";GW_SOURCE_DIR_DEFAULT=\"${PROJECT_SOURCE_DIR}\"")
target_precompile_headers(gw_test_support PRIVATE
  <vector> <string> <memory> <cmath> <opencv2/core.hpp> <opencv2/imgproc.hpp> <Eigen/Dense>
  <nlohmann/json.hpp> <gtest/gtest.h>)
if(CMAKE_POSITION_INDEPENDENT_CODE)
  # The test executables that reuse this precompiled header are compiled -fPIE; a static
  # library would be -fPIC, and GCC would then ignore the header for every test file. This
  # library is linked into executables only, so it is compiled -fPIE too (the last flag wins).
  target_compile_options(gw_test_support PRIVATE -fPIE)
endif()

gw_test_folder(common LIBS gw::common gw::camera)
gw_test_folder(security LIBS gw::security)
gw_test_folder(architecture LIBS gw::architecture)
gw_test_folder(perception LIBS gw::perception gw::sources)  # sources: the image loader
gw_test_folder(grasp LIBS gw::grasp)
gw_test_folder(execution LIBS gw::execution)
gw_test_folder(polygon LIBS gw::polygon)
gw_test_folder(bspline LIBS gw::bspline)
gw_test_folder(camera LIBS gw::camera)
gw_test_folder(simulation LIBS gw::simulation)
gw_test_folder(sources LIBS gw::sources opencv_videoio)  # writes test videos (cv::VideoWriter)
gw_test_folder(tracking LIBS gw::tracking)
gw_test_folder(target LIBS gw::target)
gw_test_folder(control LIBS gw::control)
gw_test_folder(pipeline LIBS gw::pipeline)
# Differential test against ViSP (libvisp-dev, a test-only dependency): ViSP is linked
# into this executable only, compiled without the shared precompiled header. Where ViSP
# is absent the test builds and reports itself skipped.
# Found inside a function: VISPConfig.cmake sets CMAKE_CXX_STANDARD (17) in its caller's
# scope, which must not leak into the other targets (C++20).
function(gw_find_visp)
  find_package(VISP QUIET COMPONENTS visp_core visp_visual_features visp_vs)
  set(GW_VISP_FOUND ${VISP_FOUND} PARENT_SCOPE)
endfunction()
gw_find_visp()
add_executable(gw_test_control_visp control/visp/visp_differential_test.cpp)
target_link_libraries(gw_test_control_visp PRIVATE gw::control GTest::gtest GTest::gtest_main)
if(GW_VISP_FOUND)
  target_link_libraries(gw_test_control_visp PRIVATE visp_vs visp_visual_features visp_core)
  target_compile_definitions(gw_test_control_visp PRIVATE GW_HAVE_VISP=1)
  # ViSP 3.5's headers declare constructors as template-ids (vpArray2D<Type>()), an
  # error in C++20: this one file is compiled as C++17 (the core headers it reads allow it).
  set_target_properties(gw_test_control_visp PROPERTIES CXX_STANDARD 17)
  if(GW_SANITIZE)
    # vpArray2D's copy constructor (an inline ViSP header) memcpy's a null pointer with size 0:
    # UBSan's nonnull check is turned off for this third-party code's one test, nothing else.
    target_compile_options(gw_test_control_visp PRIVATE -fno-sanitize=nonnull-attribute)
  endif()
else()
  message(STATUS "ViSP not found: ViSP.* differential tests will report skipped")
endif()
gw_register_gtests(gw_test_control_visp)
# A control step allocates nothing: this executable replaces the global operator new with a
# counting one, so it is kept apart from gw_test_control.
add_executable(gw_test_control_alloc control/alloc/control_step_allocation_test.cpp)
target_link_libraries(gw_test_control_alloc PRIVATE gw::control GTest::gtest GTest::gtest_main)
gw_register_gtests(gw_test_control_alloc)
gw_test_folder(evaluation LIBS gw::evaluation gw::execution)
gw_test_folder(cli LIBS gw::core)
if(GW_HAVE_DDS)  # remote transmission (core/middleware): loopback only, one DDS domain per test
  gw_test_folder(middleware LIBS gw::middleware)
  add_dependencies(gw_test_middleware grasp-cli grasp-robot)
  target_compile_definitions(gw_test_middleware PRIVATE GW_CLI_PATH="$<TARGET_FILE:grasp-cli>"
    GW_ROBOT_PATH="$<TARGET_FILE:grasp-robot>")
  # The openssl tool makes a keystore as SROS2 does, independently of core/security
  # (sros2_keystore_test.cpp); without it that test fails saying so.
  find_program(GW_OPENSSL_TOOL openssl)
  if(NOT GW_OPENSSL_TOOL)
    set(GW_OPENSSL_TOOL "")
  endif()
  target_compile_definitions(gw_test_middleware PRIVATE GW_OPENSSL_TOOL="${GW_OPENSSL_TOOL}")
  find_package(fastcdr QUIET)  # independent CDR encoder for the golden-bytes test
  if(fastcdr_FOUND)
    target_link_libraries(gw_test_middleware PRIVATE fastcdr)
    target_compile_definitions(gw_test_middleware PRIVATE GW_HAVE_FASTCDR)
  endif()
endif()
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
    # Parsing Qt, QCustomPlot and GoogleTest is most of a GUI test's compile time: the first
    # GUI test executable precompiles them, the others reuse its header (the same flags).
    if(NOT DEFINED _gw_gui_pch_target)
      target_precompile_headers(gw_test_${NAME} PRIVATE <QtWidgets> <QtTest> <qcustomplot.h> <gtest/gtest.h>
        <opencv2/core.hpp> <opencv2/imgproc.hpp> <nlohmann/json.hpp>)
      set(_gw_gui_pch_target gw_test_${NAME} PARENT_SCOPE)
    else()
      target_precompile_headers(gw_test_${NAME} REUSE_FROM ${_gw_gui_pch_target})
    endif()
    gw_unity_sources(gw_test_${NAME})
    gw_register_gtests(gw_test_${NAME}
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;GW_SHARED_DATA=${GW_SHARED_DATA};GW_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endfunction()
  gw_gui_test_folder(widgets LIBS gw_widgets)
  gw_gui_test_folder(app LIBS gw_workbench_lib opencv_videoio)  # writes a test video
  # grasp-cli: the track equality test's sequence and run, the secured tests' keystore
  add_dependencies(gw_test_app grasp-cli)
  target_compile_definitions(gw_test_app PRIVATE GW_CLI_PATH="$<TARGET_FILE:grasp-cli>")
  if(GW_HAVE_DDS)  # Robot > DDS with the robot in grasp-robot (tests/app/robot_dds_test.cpp)
    add_dependencies(gw_test_app grasp-robot)
    target_compile_definitions(gw_test_app PRIVATE GW_ROBOT_PATH="$<TARGET_FILE:grasp-robot>")
  endif()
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

# docs/cli.md documents every command, option and parameter of grasp-cli (taken from the built
# binary's --help and --help-params); the second test proves the check catches a missing option.
if(TARGET grasp-cli)
  add_test(NAME Docs.CliReference COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/scripts/check-cli-docs.sh
    $<TARGET_FILE:grasp-cli> ${PROJECT_SOURCE_DIR}/docs/cli.md)
  add_test(NAME Docs.CliReferenceCatchesAMissingOption
    COMMAND bash -c "sed '/^| `--dt /d' \"$1\" > \"$0\" && bash \"$2\" \"$3\" \"$0\""
      ${CMAKE_CURRENT_BINARY_DIR}/cli_without_an_option.md ${PROJECT_SOURCE_DIR}/docs/cli.md
      ${PROJECT_SOURCE_DIR}/cmake/scripts/check-cli-docs.sh $<TARGET_FILE:grasp-cli>)
  set_tests_properties(Docs.CliReferenceCatchesAMissingOption PROPERTIES
    PASS_REGULAR_EXPRESSION "command 'render': option --dt")
endif()

# No development history in the product: no "session N", "issue N" or line numbers of the
# thesis text file in any tracked file; the second test proves the check catches one.
add_test(NAME Style.NoDevelopmentHistory COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/scripts/check-history.sh)
add_test(NAME Style.NoDevelopmentHistoryCatchesViolation
  COMMAND bash -c "d=$(mktemp -d) && printf 'see the thesis, l. %d\\n' 1424 > $d/a.md && bash '${PROJECT_SOURCE_DIR}/cmake/scripts/check-history.sh' $d; rc=$?; rm -rf $d; exit $rc")
set_tests_properties(Style.NoDevelopmentHistoryCatchesViolation PROPERTIES
  PASS_REGULAR_EXPRESSION "a[.]md:1:see the thesis, l[.] 1424")

# Size limits: no file in app/, widgets/ or core/ over 400 lines, no function over 80 lines
# (free functions and functions defined in a class body).
add_test(NAME Style.Sizes COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/scripts/check-sizes.sh --strict app widgets core)
# The second test proves the check counts a function defined inside a class body: a member
# function of 85 lines in a class fails it.
add_test(NAME Style.SizesCatchesAnInClassFunction
  COMMAND bash -c "d=$(mktemp -d) && { printf 'class A {\\n public:\\n  int f(int a) {\\n'; for i in $(seq 82); do printf '    a += 1;\\n'; done; printf '    return a;\\n  }\\n};\\n'; } > $d/a.hpp && bash '${PROJECT_SOURCE_DIR}/cmake/scripts/check-sizes.sh' --strict $d; rc=$?; rm -rf $d; exit $rc")
set_tests_properties(Style.SizesCatchesAnInClassFunction PROPERTIES
  PASS_REGULAR_EXPRESSION "a[.]hpp:3: function of 85 lines")

# Install and package (cmake/GwInstall.cmake): the installed tree runs by itself, the .deb
# holds the menu entry, icon and MIME type with dependencies from dpkg-shlibdeps.
# What the build made is what must be installed and packaged (no check skipped because a part
# is missing): the programs built, and the Python module when GW_BUILD_PYTHON is on.
set(_gw_programs grasp-cli)
foreach(_p grasp-workbench grasp-robot)
  if(TARGET ${_p})
    string(APPEND _gw_programs ",${_p}")
  endif()
endforeach()
if(GW_BUILD_PYTHON)
  set(_gw_with_python python)
else()
  set(_gw_with_python no-python)
endif()
add_test(NAME Package.InstalledTreeRunsWithoutTheBuildTree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${PROJECT_VERSION} ${_gw_programs} ${_gw_with_python} ${Python3_EXECUTABLE})
add_test(NAME Package.DebHoldsTheDesktopEntryIconAndMimeType
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
          ${_gw_programs} ${_gw_with_python})
set_tests_properties(Package.InstalledTreeRunsWithoutTheBuildTree Package.DebHoldsTheDesktopEntryIconAndMimeType
  PROPERTIES TIMEOUT 300)

# The Python bindings (app/python) with pytest, against the build's grasp-cli; the Dask runs
# (grasp_workbench.distributed, a 2-worker LocalCluster) apart, as Python.Distributed.
# Under CTest a missing Python package or grasp-cli fails its tests (GW_REQUIRE_TEST_DEPS,
# tests/python/conftest.py); -rs lists what was skipped (only the shared data, when absent).
# Python.Samples runs samples/python/*.py as a user does.
if(GW_BUILD_PYTHON)
  set(_pytest ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider)
  add_test(NAME Python.Bindings
    COMMAND ${_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/python
            --ignore=${CMAKE_CURRENT_SOURCE_DIR}/python/test_distributed.py
            --ignore=${CMAKE_CURRENT_SOURCE_DIR}/python/test_samples.py)
  add_test(NAME Python.Distributed COMMAND ${_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_distributed.py)
  add_test(NAME Python.Samples COMMAND ${_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_samples.py)
  # The issue's words: `python3 -c "import grasp_workbench"` from the build tree.
  add_test(NAME Python.ImportsFromTheBuildTree
    COMMAND ${Python3_EXECUTABLE} -c "import grasp_workbench as gw, sys\nsys.exit(0 if gw.__file__.startswith(sys.argv[1]) else gw.__file__)"
            ${GW_PYTHON_BUILD_DIR})
  set_tests_properties(Python.Bindings Python.Distributed Python.Samples Python.ImportsFromTheBuildTree
    PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${GW_PYTHON_BUILD_DIR};GW_CLI=$<TARGET_FILE:grasp-cli>;GW_SOURCE_DIR=${PROJECT_SOURCE_DIR};GW_SHARED_DATA=${GW_SHARED_DATA};MPLBACKEND=Agg;GW_REQUIRE_TEST_DEPS=1")
elseif(NOT pybind11_FOUND)
  # Not built because pybind11 is missing: the suite says so instead of silently lacking the tests.
  add_test(NAME Python.Bindings
    COMMAND bash -c "echo 'the Python module was not built: pybind11 not found (Debian pybind11-dev, python3-pybind11, python3-dev; cmake/scripts/setup-deps.sh installs them)' >&2; exit 1")
endif()
