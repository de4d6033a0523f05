#pragma once
/// Writing a file so that a reader (or a run resumed after a crash) sees either the old content or
/// the whole new one, never a part: the bytes go to a temporary file beside the target, are
/// flushed to the disk (fsync), and the temporary is renamed over the target, whose directory is
/// then flushed too. Every failure (disk full, permissions, a directory in the way) throws
/// std::runtime_error naming the path and the reason, and leaves no temporary behind.

#include <filesystem>
#include <string_view>

namespace mpcb::sim {

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

/// True for the temporaries write_file_atomically makes (".<name>.tmp.<pid>"), which a process
/// killed mid-write leaves behind; they are never a result.
bool is_atomic_temporary(const std::filesystem::path& path);

}  // namespace mpcb::sim
