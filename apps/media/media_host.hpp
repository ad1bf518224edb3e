#pragma once
/// @file
/// Inside stylet-media.so: the host's services, given once by its entry function. apps/io/interruption.hpp's
/// functions there (forwarded_interruption.cpp) ask the host, whose signal handlers set the state.

#include "apps/media/media_module.hpp"

namespace stylet {

void setMediaHostServices(const MediaHostServices& services);

}  // namespace stylet
