#include "sim/batch/process_memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <fstream>

namespace mpcb::sim {

ProcessMemory process_memory() {
  ProcessMemory m;
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (statm >> pages >> resident) {
    m.rss_mib = static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
  }
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) m.peak_rss_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return m;
}

}  // namespace mpcb::sim
