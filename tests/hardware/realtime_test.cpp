#include "telos/hardware/realtime.hpp"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mman.h>

namespace telos::hardware {
namespace {

TEST(Realtime, ReportsWhatTookEffectAndExplainsRefusals) {
  const RealtimeResult r = request_realtime(10);
  // Whatever the privileges, the result must describe the thread's real scheduling.
  EXPECT_EQ(r.scheduled, sched_getscheduler(0) == SCHED_FIFO);
  EXPECT_EQ(r.message.empty(), r.scheduled && r.locked) << r.message;
  // Back to normal for the rest of the suite.
  sched_param p{};
  sched_setscheduler(0, SCHED_OTHER, &p);
  munlockall();
  EXPECT_EQ(sched_getscheduler(0), SCHED_OTHER);
}

}  // namespace
}  // namespace telos::hardware
