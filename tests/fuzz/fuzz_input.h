#pragma once
// The libFuzzer targets' common part: the readers under test take a file path, so each input
// is written to one scratch file of this process (rewritten for every input), and a reader's
// sph::Error (a named refusal of bad input) is the expected outcome; only a crash, a sanitizer
// report, a hang or another exception type counts as a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "common/error.h"

namespace sph::fuzz {

// DIR/sph_fuzz_<pid><suffix>: the suffix keeps the extension the reader may look at.
inline const std::string& scratch_path(const char* suffix) {
  static const std::string path = [&] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/sph_fuzz_" + std::to_string(::getpid()) + suffix;
  }();
  return path;
}

inline void write_input(const std::string& path, const uint8_t* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

// Runs read(path) on the input; sph::Error is a refusal (fine), anything else escapes.
template <class Read>
int run_reader(const uint8_t* data, size_t size, const char* suffix, Read&& read) {
  const std::string& path = scratch_path(suffix);
  write_input(path, data, size);
  try {
    read(path);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace sph::fuzz
