#pragma once
// The resident memory of this process, for the records of a batch run: a soak shows memory is
// flat across drives by the resident size after each drive and the peak so far.

namespace mpcb::sim {

struct ProcessMemory {
  double rss_mib = 0.0;       ///< resident now (/proc/self/statm); 0 where unavailable
  double peak_rss_mib = 0.0;  ///< the largest resident size so far (getrusage ru_maxrss)
};

ProcessMemory process_memory();

}  // namespace mpcb::sim
