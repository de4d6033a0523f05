#pragma once
// One thread at a time per object. The module releases the GIL during solves, so two Python
// threads could otherwise enter the same solver or builder at once and race on its buffers; the
// second one gets a RuntimeError instead.
#include <atomic>
#include <stdexcept>
#include <string>

namespace mpcb::python {

class ExclusiveUse {
 public:
  class Scope {
   public:
    Scope(std::atomic<bool>& busy, const char* what) : busy_(busy) {
      if (busy_.exchange(true)) {
        throw std::runtime_error(std::string(what) + " is in use by another thread (one call at a time per object)");
      }
    }
    ~Scope() { busy_.store(false); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    std::atomic<bool>& busy_;
  };
  /// Throws std::runtime_error naming `what` when another thread holds the object.
  Scope enter(const char* what) { return Scope(busy_, what); }

 private:
  std::atomic<bool> busy_{false};
};

}  // namespace mpcb::python
