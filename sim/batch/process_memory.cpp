#include "sim/batch/process_memory.hpp"

#include <sys/resource.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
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
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 info = mallinfo2();
  m.heap_mib = static_cast<double>(info.uordblks + info.hblkhd) / (1024.0 * 1024.0);
#endif
  return m;
}

// Under AddressSanitizer the sanitizer's allocator serves every allocation and glibc's arenas
// stay uninitialised: malloc_trim then reads through a null arena pointer (a crash seen in the
// sanitizer tests) and would free nothing anyway.
#if defined(__SANITIZE_ADDRESS__)
#define MPCB_GLIBC_HEAP 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MPCB_GLIBC_HEAP 0
#endif
#endif
#if !defined(MPCB_GLIBC_HEAP)
#if defined(__GLIBC__)
#define MPCB_GLIBC_HEAP 1
#else
#define MPCB_GLIBC_HEAP 0
#endif
#endif

void release_free_memory() {
#if MPCB_GLIBC_HEAP
  malloc_trim(0);
#endif
}

}  // namespace mpcb::sim
