#include "realtime/realtime_setup.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace stylet {

RealtimeSetupResult applyRealtimeSetup(int sched_fifo_priority, bool lock_memory) {
  RealtimeSetupResult r;
  r.scheduling = "off";
  r.memory = "off";
  if (sched_fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = sched_fifo_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) {
      r.scheduling_granted = true;
      r.scheduling = "SCHED_FIFO priority " + std::to_string(sched_fifo_priority);
    } else {
      r.scheduling =
          std::string("refused: ") + std::strerror(errno) + " (needs CAP_SYS_NICE or an rtprio limit)";
    }
  }
  if (lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      r.memory_locked = true;
      r.memory = "locked (mlockall)";
    } else {
      r.memory = std::string("refused: ") + std::strerror(errno) + " (needs CAP_IPC_LOCK or a memlock limit)";
    }
  }
  return r;
}

}  // namespace stylet
