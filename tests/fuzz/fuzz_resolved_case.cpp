// libFuzzer target: the resolved case file (CASE.xml, gencase's output that solve reads).
#include "common/case_description.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return sph::fuzz::run_reader(data, size, ".xml", [](const std::string& p) { sph::read_case_xml(p); });
}
