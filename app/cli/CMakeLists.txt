# grasp-cli: every sub-command is a file here that registers itself (command.hpp);
# options are declared with CLI11 (Debian libcli11-dev, header only).
find_package(CLI11 REQUIRED)
file(GLOB _cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER _cli_srcs EXCLUDE REGEX ".*/main\\.cpp$")
add_library(gw_cli_commands OBJECT ${_cli_srcs})
target_link_libraries(gw_cli_commands PUBLIC gw::core CLI11::CLI11)
target_include_directories(gw_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gw_cli_commands PRIVATE -Wall -Wextra)
target_precompile_headers(gw_cli_commands REUSE_FROM gw_common)
add_executable(grasp-cli main.cpp $<TARGET_OBJECTS:gw_cli_commands>)
target_link_libraries(grasp-cli PRIVATE gw::core CLI11::CLI11)
target_compile_options(grasp-cli PRIVATE -Wall -Wextra)
target_include_directories(grasp-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
