// libFuzzer target: any bytes as a calibration file (stylet-calibration/1). Reading returns three curves or
// throws ConfigError naming the file; anything else is a bug.

#include "fuzz/fuzz_input_file.hpp"
#include "plugins/plugin_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = stylet::fuzz::writeInputFile(data, size, "calibration.yaml");
  try {
    const auto curves = stylet::readCalibrationFile(file.string());
    for (const auto& curve : curves) (void)curve.tension(curve.curvature(3.0));
  } catch (const stylet::ConfigError&) {
  }
  return 0;
}
