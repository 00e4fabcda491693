gw_core_module(grasp DEPS perception)
# The per-point kernels (curvature.cpp, pair_kernels.cpp: GW_VECTOR_LOOP) vectorize only without errno
# and floating-point traps (sqrt, selects); the values are the same.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(curvature.cpp pair_kernels.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math"
                                                       SKIP_PRECOMPILE_HEADERS ON)
endif()
