#pragma once
// Test helpers for configuration readers: a configuration file's text with one place edited, and
// checks on error messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace mpcb::config_io::testing {

inline std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `text` with the first occurrence of `from` (after `after`) replaced by `to`; `line` receives the
/// 1-based line of the replacement.
inline std::string edited(std::string text, const std::string& from, const std::string& to, int& line,
                          const std::string& after = "") {
  const std::size_t start = after.empty() ? 0 : text.find(after);
  EXPECT_NE(start, std::string::npos) << after;
  const std::size_t pos = text.find(from, start);
  EXPECT_NE(pos, std::string::npos) << from;
  if (start == std::string::npos || pos == std::string::npos) return text;
  line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
  text.replace(pos, from.size(), to);
  return text;
}

inline void expect_contains(const std::string& msg, const std::string& part) {
  EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
}

}  // namespace mpcb::config_io::testing
