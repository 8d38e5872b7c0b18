// The journal of a sweep in its output folder (docs/campaigns.md, "Resuming"): DIR/journal/campaign.json holds
// what the sweep computes (the campaign text, its base description and the solve mode), and
// DIR/journal/tasks/task_<id>.csv the finished row of each task, each written atomically (core/atomic_file.h), so
// a killed sweep leaves only complete rows and a restart runs exactly the tasks that have none.
#pragma once
#include <filesystem>
#include <set>
#include <string>

namespace rtb::verify {

class SweepJournal {
 public:
  // Opens DIR's journal for a sweep identified by `key`, creating it in an empty or new DIR. Throws ConfigError
  // when DIR holds a journal of another sweep (another campaign, base or --exact) or is a non-empty folder without
  // a journal, naming the folder and the fix.
  SweepJournal(const std::filesystem::path& dir, const std::string& key);

  std::set<long long> finished() const;           // ids with a row
  long long finished_count() const;
  void record(long long id, const std::string& row) const;  // one CSV line without the line break
  std::string row(long long id) const;            // InternalError if missing
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_, tasks_;
  std::filesystem::path task_file(long long id) const;
};

}  // namespace rtb::verify
