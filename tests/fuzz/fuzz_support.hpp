#pragma once
// Shared by the libFuzzer targets: the fuzzed bytes as a file (the loaders take
// paths, as the CLI and the workbench call them) and the one rule every target
// checks: bad input may only end in gw::Error (InputError / ParameterError, a
// message naming the file); any other exception is a finding and aborts.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "common/error.hpp"

namespace gw::fuzz {

/// A per-process file with the fuzzed bytes, in $TMPDIR (default /tmp), named `stem` + `ext`.
inline std::string writeInput(const uint8_t* data, size_t size, const std::string& ext,
                              const std::string& stem = "gw_fuzz_input") {
  const char* tmp = std::getenv("TMPDIR");
  const std::string path =
      std::string(tmp && *tmp ? tmp : "/tmp") + "/" + stem + "_" + std::to_string(getpid()) + ext;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// Runs `f`; gw::Error is the expected outcome of bad input, anything else aborts.
template <class F>
void expectOnlyGwErrors(F&& f) {
  try {
    f();
  } catch (const gw::Error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "finding: exception that is not a gw::Error escaped the loader: %s\n", e.what());
    std::abort();
  }
}

}  // namespace gw::fuzz
