#pragma once
// The resident memory of this process, for the records of a batch run: a soak shows memory is
// flat across drives by the resident size after each drive and the peak so far.

namespace mpcb::sim {

struct ProcessMemory {
  double rss_mib = 0.0;       ///< resident now (/proc/self/statm); 0 where unavailable
  double peak_rss_mib = 0.0;  ///< the largest resident size so far (getrusage ru_maxrss)
  double heap_mib = 0.0;      ///< allocated on the heap now (glibc mallinfo2); 0 where unavailable
};

ProcessMemory process_memory();

/// Gives the heap's free memory back to the system (glibc malloc_trim; nothing elsewhere). A
/// batch calls it after each drive: a drive's log is tens of megabytes, freed when the drive is
/// recorded, and without it the allocator keeps the high-water mark of every arena resident.
void release_free_memory();

}  // namespace mpcb::sim
