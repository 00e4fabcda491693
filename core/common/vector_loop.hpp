#pragma once
// GW_VECTOR_LOOP: marks a hot, simple loop function to be compiled twice, for
// baseline x86-64 and for AVX2 (the loader picks the one the CPU runs: GCC/Clang
// target_clones), and, with GCC, vectorized as at -O3 whatever the build type
// (-O2 only vectorizes loops whose trip count is known). Used where a benchmark
// shows the gain (perception: the valley analysis's block convolution, the
// threshold; tests/benchmarks/perception_stages.cpp).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define GW_VECTOR_LOOP __attribute__((target_clones("avx2", "default"), optimize("O3")))
#elif defined(__clang__) && defined(__x86_64__)
#define GW_VECTOR_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define GW_VECTOR_LOOP
#endif
