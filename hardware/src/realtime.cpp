#include "telos/hardware/realtime.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace telos::hardware {

RealtimeResult request_realtime(int priority) {
  RealtimeResult r;
  sched_param p{};
  p.sched_priority = std::clamp(priority, 1, 99);
  if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
    r.scheduled = true;
  } else {
    r.message = std::string("SCHED_FIFO refused: ") + std::strerror(errno);
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    r.locked = true;
  } else {
    if (!r.message.empty()) r.message += "; ";
    r.message += std::string("mlockall refused: ") + std::strerror(errno);
  }
  return r;
}

}  // namespace telos::hardware
