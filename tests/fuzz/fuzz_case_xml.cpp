// libFuzzer target: gencase's reader of DualSPHysics-style case XML (parse and draw on the
// lattice; the lattice is capped so that an input cannot ask for gigabytes).
#include "fuzz_input.h"
#include "gencase/case_model.h"
#include "gencase/lattice.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  sph::gen::set_lattice_node_limit(2e6);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return sph::fuzz::run_reader(data, size, "_Def.xml",
                               [](const std::string& p) { sph::gen::load_case(p, std::nullopt); });
}
