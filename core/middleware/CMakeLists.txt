# ROS 2 messages as Cyclone DDS C types (idlc), final extensibility, no keys (XCDR1).
set(_idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/idl)
idlc_generate(TARGET gw_dds_idl
  FILES ${_idl_dir}/builtin_interfaces.idl ${_idl_dir}/std_msgs.idl ${_idl_dir}/geometry_msgs.idl
        ${_idl_dir}/sensor_msgs.idl ${_idl_dir}/grasp_workbench_msgs.idl
  INCLUDES ${_idl_dir}
  DEFAULT_EXTENSIBILITY final)
add_library(gw_dds_msgs STATIC)
target_link_libraries(gw_dds_msgs PRIVATE gw_dds_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(gw_dds_msgs PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(gw_dds_msgs gw_dds_idl_generate)

# The shipped loopback-only configuration, compiled in (used unless CYCLONEDDS_URI is set).
file(READ ${PROJECT_SOURCE_DIR}/samples/cyclonedds-local.xml _xml)
string(FIND "${_xml}" "<CycloneDDS" _start)  # inline XML in CYCLONEDDS_URI: from the root element on
string(SUBSTRING "${_xml}" ${_start} -1 GW_DDS_LOCAL_XML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/samples/cyclonedds-local.xml)
configure_file(local_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/gw_local_config.hpp @ONLY)

gw_core_module(middleware DEPS pipeline target simulation sources architecture security common)
target_link_libraries(gw_middleware PUBLIC gw_dds_msgs)
# DDS Security plugins (libdds_security_auth/ac/crypto.so): Debian ships them outside the
# loader's path, in libddsc0debian's own folder. GW_DDS_SECURITY_PLUGIN_DIR overrides it at run time.
find_path(GW_DDS_SECURITY_PLUGIN_DIR libdds_security_auth.so
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib
  NO_DEFAULT_PATH)
if(GW_DDS_SECURITY_PLUGIN_DIR)
  set_source_files_properties(dds_security.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
    COMPILE_DEFINITIONS "GW_DDS_SECURITY_PLUGIN_DIR=\"${GW_DDS_SECURITY_PLUGIN_DIR}\"")
else()
  message(STATUS "DDS Security plugins not found: --keystore will fail (package libddsc0debian)")
endif()
