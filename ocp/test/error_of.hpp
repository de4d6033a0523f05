#pragma once
/// The message of the exception `f` throws, or "<no exception>": for tests that check what an error
/// says.

#include <exception>
#include <string>

namespace mpcb::ocp::testing {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "<no exception>";
}

}  // namespace mpcb::ocp::testing
