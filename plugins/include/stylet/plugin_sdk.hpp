#pragma once
/// @file
/// The C++ side of the stylet plugin SDK, header-only over stylet/plugin_api.h, one concept a header under
/// stylet/sdk/ (this header includes them all): declaring configuration keys (key_table.hpp), reading the
/// resolved configuration (config.hpp), the controller and driver interfaces (controller.hpp, driver.hpp,
/// shape_writer.hpp), and the entry-point boilerplate (plugin_glue.hpp: STYLET_CONTROLLER_PLUGIN,
/// STYLET_DRIVER_PLUGIN). A plugin written with it needs nothing else of stylet.
///
/// A controller derives from stylet::sdk::Controller, a driver from stylet::sdk::Driver; each has a
/// constructor taking `const stylet::sdk::Config&` and a static `void declareKeys(stylet::sdk::KeyTable&)`.
/// Throw stylet::sdk::Error (or any std::exception) to fail a call: the glue turns it into a status and a
/// one-line reason, since no exception may cross the C ABI.

#include "stylet/sdk/config.hpp"
#include "stylet/sdk/controller.hpp"
#include "stylet/sdk/driver.hpp"
#include "stylet/sdk/error.hpp"
#include "stylet/sdk/key_table.hpp"
#include "stylet/sdk/plugin_glue.hpp"
#include "stylet/sdk/shape_writer.hpp"
#include "stylet/sdk/sized_structs.hpp"
