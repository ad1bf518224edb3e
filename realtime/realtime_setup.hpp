#pragma once
/// @file
/// Optional real-time settings for the calling process: SCHED_FIFO at a priority and mlockall, each tried
/// and its outcome described (a refusal, e.g. without CAP_SYS_NICE or a memlock limit, is reported, not
/// fatal).

#include <string>

namespace stylet {

struct RealtimeSetupResult {
  bool scheduling_granted = false, memory_locked = false;
  std::string scheduling, memory;  ///< "off", "SCHED_FIFO priority 50", or "refused: <reason>"
};

/// priority 0 leaves scheduling alone; lock_memory false leaves memory alone.
RealtimeSetupResult applyRealtimeSetup(int sched_fifo_priority, bool lock_memory);

}  // namespace stylet
