#pragma once
/// Reading an input file whole, with a bound: a path that is a directory, a device that never
/// ends (/dev/zero), a FIFO or a file larger than `max_bytes` is refused with a message naming
/// the path, instead of a read that fails without one or never ends.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace mpcb::config_io {

/// Inputs of the project (configurations, scenarios, summaries) are far below this.
inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;

/// A file that cannot be read as an input: what() is "<path>: <reason>".
class InputFileError : public std::invalid_argument {
 public:
  InputFileError(const std::string& path, const std::string& reason)
      : std::invalid_argument(path + ": " + reason), reason_(reason) {}
  /// What is wrong, without the path: "is a directory, not a file", "cannot open: …".
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

/// The bytes of the regular file at `path`. Throws InputFileError (cannot be opened, not a
/// regular file, larger than max_bytes).
std::string read_text_file(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

}  // namespace mpcb::config_io
