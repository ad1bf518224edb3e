#pragma once
/// @file
/// Configuration pieces the shipped plugins share: the tension-mapping keys (declared once, read from the
/// resolved configuration, with an optional calibration file). Errors name the key path or the file.

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <stylet/plugin_sdk.hpp>

#include "controller/tension_mapping.hpp"
#include "plugins/calibration_file.hpp"
#include "plugins/config_error.hpp"

namespace stylet {

/// Declares the mapping keys below `prefix` ("mapping."): c per tendon, theta_e, the tension limit and
/// an optional calibration file. `whose` names the model in the docs.
void declareMappingKeys(sdk::KeyTable& keys, const std::string& prefix, const std::string& whose);

/// Reads the keys declareMappingKeys declared; `section` names them in errors ("controller.mapping").
TensionMappingParameters readTensionMapping(const sdk::Config& config, const std::string& prefix,
                                            const std::string& section);

Eigen::Vector3d toVector3(const std::array<double, 3>& v);

}  // namespace stylet
