#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/batch/atomic_file.hpp"

namespace mpcb::sim {
namespace {

std::string content(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One directory per test: ctest runs the tests of this file in parallel processes.
std::filesystem::path fresh_dir() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mpcb_atomic_file_test_" + std::string(test->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AtomicFile, ReplacesTheWholeFile) {
  const auto dir = fresh_dir();
  write_file_atomically(dir / "a.json", "first");
  write_file_atomically(dir / "a.json", "second");
  EXPECT_EQ(content(dir / "a.json"), "second");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
}

TEST(AtomicFile, ADiskThatFillsUpIsAnErrorNamingThePathAndKeepsTheOldFile) {
  // A file size limit fails write() as a full disk does (EFBIG instead of ENOSPC), without root.
  const auto dir = fresh_dir();
  write_file_atomically(dir / "summary.json", "old");
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    write_file_atomically(dir / "summary.json", std::string(100000, 'x'));
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(message.find("cannot write " + (dir / "summary.json").string() + ": writing: "), std::string::npos)
      << message;
  EXPECT_EQ(content(dir / "summary.json"), "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1)
      << "a temporary file was left behind";
}

TEST(AtomicFile, AMissingDirectoryIsAnErrorNamingThePath) {
  const auto dir = fresh_dir();
  try {
    write_file_atomically(dir / "no" / "such.json", "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "no" / "such.json").string()), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, RecognisesItsTemporaries) {
  EXPECT_TRUE(is_atomic_temporary("/x/.AL_3.json.tmp.123"));
  EXPECT_FALSE(is_atomic_temporary("/x/AL_3.json"));
}

}  // namespace
}  // namespace mpcb::sim
