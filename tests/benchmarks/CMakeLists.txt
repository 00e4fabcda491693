# Google Benchmark programs (not run by CTest): gw_bench_<name> from each .cpp.
# dds_*.cpp measure the DDS middleware and are built only with Cyclone DDS.
# The source folder compiled into one small object (tests/support/build_paths.cpp, read through
# bench_paths.hpp), so that no benchmark object depends on the folder it is built in.
add_library(gw_bench_paths OBJECT ${PROJECT_SOURCE_DIR}/tests/support/build_paths.cpp)
target_compile_definitions(gw_bench_paths PRIVATE GW_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}"
  GW_SHARED_DATA_DEFAULT="${GW_SHARED_DATA}")
file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${_bench_srcs})
  get_filename_component(_n ${src} NAME_WE)
  if(_n MATCHES "^dds_" AND NOT GW_HAVE_DDS)
    continue()
  endif()
  add_executable(gw_bench_${_n} ${src})
  target_link_libraries(gw_bench_${_n} PRIVATE gw_bench_paths gw::core benchmark::benchmark opencv_imgcodecs)
  if(_n MATCHES "^dds_")
    target_link_libraries(gw_bench_${_n} PRIVATE gw::middleware)
    target_compile_definitions(gw_bench_${_n} PRIVATE GW_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
  endif()
  target_precompile_headers(gw_bench_${_n} REUSE_FROM gw_common)
  if(CMAKE_POSITION_INDEPENDENT_CODE)
    # gw_common's precompiled header is -fPIC (the core libraries go into the Python module):
    # the program's one file is compiled -fPIC too (the last flag wins), else GCC ignores it.
    target_compile_options(gw_bench_${_n} PRIVATE -fPIC)
  endif()
  target_compile_definitions(gw_bench_${_n} PRIVATE GW_BENCH_SHARED_DATA="${GW_SHARED_DATA}")
endforeach()
