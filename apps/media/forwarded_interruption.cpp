// apps/io/interruption.hpp inside stylet-media.so: the host installed the signal handlers and holds what
// arrived, so each function asks it (apps/io/interruption.cpp is the host's own implementation).
#include "apps/io/interruption.hpp"
#include "apps/media/media_host.hpp"

namespace stylet {
namespace {

MediaHostServices host_services{};

}  // namespace

void setMediaHostServices(const MediaHostServices& services) { host_services = services; }

void makeInterruptionImmediate() { host_services.make_interruption_immediate(); }

bool interruptionRequested() { return host_services.interruption_requested(); }

int interruptionExitCode() { return host_services.interruption_exit_code(); }

const char* interruptionText() { return host_services.interruption_text(); }

}  // namespace stylet
