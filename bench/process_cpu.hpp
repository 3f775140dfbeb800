#pragma once
// CPU time of the whole benchmark process, for parallel-efficiency counters.

#include <sys/resource.h>

namespace telos::bench {

/// CPU seconds (user + system) used by the whole process so far, every thread included.
inline double process_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

}  // namespace telos::bench
