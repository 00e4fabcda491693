# Google Benchmark programs (not run by CTest): gw_bench_<name> from each .cpp.
file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${_bench_srcs})
  get_filename_component(_n ${src} NAME_WE)
  add_executable(gw_bench_${_n} ${src})
  target_link_libraries(gw_bench_${_n} PRIVATE gw::core benchmark::benchmark)
  target_precompile_headers(gw_bench_${_n} REUSE_FROM gw_common)
  target_compile_definitions(gw_bench_${_n} PRIVATE GW_BENCH_SHARED_DATA="${GW_SHARED_DATA}")
endforeach()
