# libFuzzer targets (GW_BUILD_FUZZERS, clang only): gw_fuzz_<loader> from each
# fuzz_<loader>.cpp, linked with -fsanitize=fuzzer on top of the sanitizers of
# the whole build (GW_SANITIZE, address,undefined by default for fuzzers).
# Seed corpora: corpus/<loader>/ (small files made from samples/), copied at
# run time by cmake/scripts/run-fuzz-smoke.sh together with samples/ itself.
file(GLOB _fuzz_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${_fuzz_srcs})
  get_filename_component(_n ${src} NAME_WE)
  string(REPLACE "fuzz_" "" _n ${_n})
  add_executable(gw_fuzz_${_n} ${src} fuzz_support.hpp)
  # Not linked with opencv_imgcodecs: the image target decodes through the product's
  # plugin (core/common/opencv_io.hpp), loaded on the first image, so that OpenCV reads
  # OPENCV_IO_MAX_IMAGE_PIXELS after LLVMFuzzerInitialize has set it (linked, imgcodecs
  # read it at start-up, kept its 2^30 default, and a 1 KB JPEG header made it allocate
  # 379 MB: peak RSS in steps of ~400 MB).
  target_link_libraries(gw_fuzz_${_n} PRIVATE gw::core)
  target_compile_options(gw_fuzz_${_n} PRIVATE -fsanitize=fuzzer)
  target_link_options(gw_fuzz_${_n} PRIVATE -fsanitize=fuzzer)
endforeach()
