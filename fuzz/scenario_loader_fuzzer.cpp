// libFuzzer target: any bytes as a scenario file. Loading either succeeds or throws ScenarioError; anything
// else (another exception, a crash, a sanitizer report, a hang) is a bug.

#include "apps/scenario/scenario.hpp"
#include "fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (stylet::fuzz::namesASharedLibrary(data, size)) return -1;  // not added to the corpus
  const auto file = stylet::fuzz::writeInputFile(data, size, "scenario.yaml");
  try {
    stylet::loadScenario(file.string());
  } catch (const stylet::ScenarioError&) {
  }
  return 0;
}
