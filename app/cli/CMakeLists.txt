# grasp-cli: every sub-command is a file here that registers itself (command.hpp);
# options are declared with CLI11 (Debian libcli11-dev, header only).
find_package(CLI11 REQUIRED)
# What the Python module (app/python) shares with the commands: the JSON documents, the
# parameter options' checks and messages, the tracking loop, the execution run and report,
# the benchmark's reports.
set(_cli_shared grasp_json.cpp result_json.cpp options.cpp track_run.cpp execute_run.cpp execute_report.cpp
    eval_report.cpp)
add_library(gw_cli_shared STATIC ${_cli_shared})
target_link_libraries(gw_cli_shared PUBLIC gw::core CLI11::CLI11)
target_include_directories(gw_cli_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gw_cli_shared PRIVATE -Wall -Wextra)
target_precompile_headers(gw_cli_shared REUSE_FROM gw_common)
gw_unity_sources(gw_cli_shared)
file(GLOB _cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER _cli_srcs EXCLUDE REGEX ".*/(main|grasp_json|result_json|options|track_run|execute_run|execute_report|eval_report)\\.cpp$")
add_library(gw_cli_commands OBJECT ${_cli_srcs})
target_link_libraries(gw_cli_commands PUBLIC gw_cli_shared gw::core CLI11::CLI11)
target_include_directories(gw_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gw_cli_commands PRIVATE -Wall -Wextra)
target_precompile_headers(gw_cli_commands REUSE_FROM gw_common)
gw_unity_sources(gw_cli_commands)
add_executable(grasp-cli main.cpp $<TARGET_OBJECTS:gw_cli_commands>)
target_link_libraries(grasp-cli PRIVATE gw_cli_shared gw::core CLI11::CLI11)
target_compile_options(grasp-cli PRIVATE -Wall -Wextra)
target_include_directories(grasp-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(GW_HAVE_DDS)  # --robot dds, dds: sources (core/middleware)
  target_link_libraries(gw_cli_commands PUBLIC gw::middleware)
  target_compile_definitions(gw_cli_commands PUBLIC GW_HAVE_DDS)
  target_link_libraries(grasp-cli PRIVATE gw::middleware)
  target_compile_definitions(grasp-cli PRIVATE GW_HAVE_DDS)
endif()
install(TARGETS grasp-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
