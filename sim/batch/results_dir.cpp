#include "sim/batch/results_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "config_io/text_file.hpp"
#include "sim/batch/atomic_file.hpp"

namespace mpcb::sim {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRunFormat = "mpcb-run/1";
constexpr const char* kRecordFormat = "mpcb-drive/1";

[[noreturn]] void refuse(const fs::path& dir, const std::string& what) {
  throw std::runtime_error("results directory " + dir.string() + ": " + what);
}

bool has_entries(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && !fs::is_empty(dir, ec);
}

/// Temporaries of writes a killed run did not finish: never results, so they go.
void remove_temporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (is_atomic_temporary(e.path())) fs::remove(e.path(), ec);
  }
}

nlohmann::json parse_file(const fs::path& path) {
  const std::string text = config_io::read_text_file(path.string());
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not JSON: " + e.what());
  }
}

}  // namespace

ResultsDir::ResultsDir(const fs::path& dir) : dir_(dir) {
  if (dir.empty()) throw std::runtime_error("results directory: the name is empty");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) refuse(dir, "exists and is not a directory");
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) refuse(dir, "cannot be created: " + ec.message());
  const fs::path lock = dir / ".lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) refuse(dir, std::string("cannot write in it: ") + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {0};
    const ssize_t n = ::pread(lock_fd_, pid, sizeof pid - 1, 0);
    ::close(lock_fd_);
    lock_fd_ = -1;
    refuse(dir, "in use by another mpcb run" + (n > 0 ? " (pid " + std::string(pid) + ")" : std::string()) +
                    "; wait for it to end or use another --out");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0) {
    const int error = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    refuse(dir, std::string("cannot write in it: ") + std::strerror(error));
  }
  remove_temporaries(dir);
  remove_temporaries(dir / "records");
  remove_temporaries(dir / "drives");
}

ResultsDir::~ResultsDir() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing releases the lock
}

bool ResultsDir::bind(const nlohmann::json& identity, bool must_continue) {
  nlohmann::json want = identity;
  want["format"] = kRunFormat;
  const fs::path run = dir_ / "run.json";
  std::error_code ec;
  if (fs::exists(run, ec)) {
    const nlohmann::json have = parse_file(run);
    nlohmann::json keys = want;
    keys.update(have);  // the union of both key sets
    for (const auto& item : keys.items()) {
      const std::string key = item.key();  // not a structured binding: clang 14 cannot capture those
      const auto value = [&](const nlohmann::json& j) { return j.contains(key) ? j[key].dump() : "(absent)"; };
      if (value(have) != value(want)) {
        refuse(dir_, "holds another run: " + key + " is " + value(have) + " there, " + value(want) +
                         " here; use another --out (or remove the directory)");
      }
    }
    return true;
  }
  if (must_continue) refuse(dir_, "--resume: it holds no run to resume (no run.json)");
  if (fs::exists(dir_ / "summary.json", ec) || has_entries(dir_ / "records") || has_entries(dir_ / "drives")) {
    refuse(dir_, "holds results but no run.json (not written by this mpcb run); use another --out");
  }
  fs::create_directories(dir_ / "records", ec);
  fs::create_directories(dir_ / "drives", ec);
  write("run.json", want.dump(2) + "\n");
  return false;
}

std::string ResultsDir::replay_name(const std::string& scenario, std::uint64_t seed) {
  return "drives/" + scenario + "_" + std::to_string(seed) + ".json";
}

DriveRecord ResultsDir::parse_record(const std::string& text, const std::string& scenario, std::uint64_t seed) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object() || j.value("format", "") != kRecordFormat) throw std::invalid_argument("not a drive record");
    DriveRecord r;
    r.scenario = j.at("scenario").get<std::string>();
    r.seed = j.at("seed").get<std::uint64_t>();
    if (r.scenario != scenario || r.seed != seed) {
      throw std::invalid_argument("records " + r.scenario + " seed " + std::to_string(r.seed));
    }
    r.success = j.at("success").get<bool>();
    r.reason = j.at("reason").get<std::string>();
    r.message = j.at("message").get<std::string>();
    r.replay = j.at("replay").get<std::string>();
    if (!r.replay.empty() && r.replay != replay_name(scenario, seed)) {
      throw std::invalid_argument("replay '" + r.replay + "' is not " + replay_name(scenario, seed));
    }
    r.summary = ScenarioSummary::from_json(j.at("summary"));
    if (const auto m = j.find("memory"); m != j.end()) {  // absent in records of earlier versions
      r.memory.rss_mib = m->at("rss_mib").get<double>();
      r.memory.peak_rss_mib = m->at("peak_rss_mib").get<double>();
      r.memory.heap_mib = m->value("heap_mib", 0.0);
    }
    if (r.summary.drives() != 1 || (r.summary.successes() == 1) != r.success) {
      throw std::invalid_argument("its summary is not that of one drive with its outcome");
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

std::optional<DriveRecord> ResultsDir::read_record(const std::string& scenario, std::uint64_t seed) const {
  const fs::path path = dir_ / "records" / (scenario + "_" + std::to_string(seed) + ".json");
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  try {
    return parse_record(config_io::read_text_file(path.string()), scenario, seed);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path.string() + ": " + e.what() + "; remove it to drive that drive again");
  }
}

void ResultsDir::write_record(const DriveRecord& r) const {
  const nlohmann::json j = {{"format", kRecordFormat}, {"scenario", r.scenario}, {"seed", r.seed},
                            {"success", r.success},    {"reason", r.reason},     {"message", r.message},
                            {"replay", r.replay},      {"summary", r.summary.to_json(true)},
                            {"memory", {{"rss_mib", r.memory.rss_mib}, {"peak_rss_mib", r.memory.peak_rss_mib},
                                        {"heap_mib", r.memory.heap_mib}}}};
  write("records/" + r.scenario + "_" + std::to_string(r.seed) + ".json", j.dump() + "\n");
}

void ResultsDir::write(const std::string& relative, std::string_view bytes) const {
  const fs::path path = dir_ / relative;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  write_file_atomically(path, bytes);
}

void ResultsDir::remove(const std::string& relative) const {
  std::error_code ec;
  fs::remove(dir_ / relative, ec);
}

}  // namespace mpcb::sim
