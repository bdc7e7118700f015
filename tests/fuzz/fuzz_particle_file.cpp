// libFuzzer target: the particle and snapshot reader (CASE.bin, Part_NNNN.bin): the header
// alone and the whole file.
#include "common/particle_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return sph::fuzz::run_reader(data, size, ".bin", [](const std::string& p) {
    uint64_t count = 0;
    try {
      sph::read_particle_info(p, &count);
    } catch (const sph::Error&) {
    }
    sph::read_particle_file(p);
  });
}
