// The sweep journal (see sweep_journal.h).
#include "verify/campaigns/sweep_journal.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace rtb::verify {

namespace fs = std::filesystem;

namespace {
constexpr const char* kPrefix = "task_";
constexpr const char* kSuffix = ".csv";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The id of a finished task's file name, or -1 for anything else (a temporary file of a killed write).
long long id_of(const std::string& name) {
  const std::string pre = kPrefix, suf = kSuffix;
  if (name.size() <= pre.size() + suf.size() || name.compare(0, pre.size(), pre) != 0 ||
      name.compare(name.size() - suf.size(), suf.size(), suf) != 0) {
    return -1;
  }
  const std::string digits = name.substr(pre.size(), name.size() - pre.size() - suf.size());
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 15) return -1;
  return std::stoll(digits);
}
}  // namespace

SweepJournal::SweepJournal(const fs::path& dir, const std::string& key) : dir_(dir / "journal"), tasks_(dir_ / "tasks") {
  std::error_code ec;
  const fs::path key_file = dir_ / "campaign.json";
  const bool resumed = fs::exists(key_file, ec);
  if (resumed) {
    if (slurp(key_file) != key) {
      throw ConfigError("--out " + dir.string() +
                        ": holds a sweep of another campaign (or another base description or --exact): give a new "
                        "--out folder, or delete this one to start over");
    }
  } else {
    if (fs::exists(dir, ec) && fs::is_directory(dir, ec) && !fs::is_empty(dir, ec)) {
      throw ConfigError("--out " + dir.string() + ": is a non-empty folder without a sweep journal: give a new or "
                                                  "empty folder (a sweep never writes over other files)");
    }
    ensure_output_dir(dir);  // first the folder the user named, so that a refusal names the --out path itself
  }
  ensure_output_dir(tasks_);  // journal/ and journal/tasks/, before the key that marks the folder as a sweep's
  if (!resumed) write_file_atomic(key_file, key);
}

fs::path SweepJournal::task_file(long long id) const { return tasks_ / fmt::format("{}{:08d}{}", kPrefix, id, kSuffix); }

std::set<long long> SweepJournal::finished() const {
  std::set<long long> ids;
  for (const auto& e : fs::directory_iterator(tasks_)) {
    const long long id = id_of(e.path().filename().string());
    if (id >= 0) ids.insert(id);
  }
  return ids;
}

long long SweepJournal::finished_count() const { return (long long)finished().size(); }

void SweepJournal::record(long long id, const std::string& row) const { write_file_atomic(task_file(id), row + "\n"); }

std::string SweepJournal::row(long long id) const {
  const auto p = task_file(id);
  std::error_code ec;
  if (!fs::exists(p, ec)) throw InternalError(fmt::format("sweep journal: task {} has no row", id));
  std::string s = slurp(p);
  if (s.empty() || s.back() != '\n') throw InternalError(fmt::format("sweep journal: row of task {} is incomplete", id));
  s.pop_back();
  return s;
}

}  // namespace rtb::verify
