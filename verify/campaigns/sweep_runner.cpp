// The sweep runner (see sweep_runner.h).
#include "verify/campaigns/sweep_runner.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/atomic_file.h"
#include "core/error.h"
#include "verify/campaigns/design_runner.h"
#include "verify/campaigns/sweep_journal.h"
#include "verify/campaigns/sweep_plots.h"
#include "verify/campaigns/task_expansion.h"

namespace rtb::verify {

namespace {

using Clock = std::chrono::steady_clock;

std::string join(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t k = 0; k < cells.size(); ++k) s += (k ? "," : "") + cells[k];
  return s;
}

// Contiguous pieces of remaining task ids, each of one design: a design in ceil(jobs / designs) pieces.
std::vector<std::vector<long long>> work_units(const CampaignSpec& c, const std::set<long long>& done, int jobs) {
  const int designs = design_count(c);
  const long long per_design = (long long)c.seasons.size() * (long long)c.hours.size();
  const int pieces = std::max(1, (jobs + designs - 1) / designs);
  std::vector<std::vector<long long>> units;
  for (int d = 0; d < designs; ++d) {
    std::vector<long long> todo;
    for (long long id = d * per_design; id < (d + 1) * per_design; ++id) {
      if (!done.count(id)) todo.push_back(id);
    }
    const std::size_t size = (todo.size() + std::size_t(pieces) - 1) / std::size_t(pieces);
    for (std::size_t a = 0; a < todo.size(); a += size) {
      units.emplace_back(todo.begin() + long(a), todo.begin() + long(std::min(todo.size(), a + size)));
    }
  }
  return units;
}

// One worker: the units w, w + jobs, ... Returns the exit code.
int run_worker(const CampaignSpec& c, const SweepJournal& journal, const std::vector<std::vector<long long>>& units,
               int w, int jobs, bool exact) {
  try {
    std::unique_ptr<DesignRunner> runner;
    int design = -1;
    for (std::size_t u = std::size_t(w); u < units.size(); u += std::size_t(jobs)) {
      for (long long id : units[u]) {
        const auto t = task_of(c, id);
        if (t.design != design) {
          runner.reset();
          runner = std::make_unique<DesignRunner>(c, t.design, exact);
          design = t.design;
        }
        auto cells = task_parameter_cells(c, t);
        const auto fig = runner->figures(t);
        cells.insert(cells.end(), fig.begin(), fig.end());
        journal.record(id, join(cells));
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << error_report(e) << " (sweep worker " << w << ")\n";
    return exit_code(e);
  }
}

std::string duration(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

[[noreturn]] void rethrow_worker_failure(int code, int worker) {
  const std::string msg = fmt::format("sweep worker {} failed (its error is above); the finished tasks are kept in "
                                      "the journal and a rerun resumes from them", worker);
  if (code == kExitBadInput) throw ConfigError(msg);
  if (code == kExitUnsolvable) throw ModelError(msg);
  throw InternalError(msg);
}

}  // namespace

std::string results_header(const CampaignSpec& c) {
  auto h = task_parameter_header(c);
  const auto f = figure_header(c);
  h.insert(h.end(), f.begin(), f.end());
  return join(h);
}

SweepSummary run_sweep(const CampaignSpec& c, const std::string& campaign_text, const SweepOptions& o) {
  if (o.jobs < 1 || o.jobs > 1024) throw ConfigError(fmt::format("--jobs {}: give 1 to 1024 worker processes", o.jobs));
  const auto t0 = Clock::now();
  SweepSummary s;
  s.tasks = task_count(c);
  // Every design's description is checked before any work: a bad override is exit 2 at once.
  for (int d = 0; d < design_count(c); ++d) design_description(c, d);
  const nlohmann::json key = {{"campaign", campaign_text}, {"base", c.base_json}, {"exact", o.exact}, {"format", 1}};
  const SweepJournal journal(o.out, key.dump(1));
  const auto done = journal.finished();
  s.resumed = (long long)done.size();
  s.fast_path = c.fast_path && !o.exact && !c.adjustment.enabled;
  const auto units = work_units(c, done, o.jobs);
  const int jobs = std::min<int>(o.jobs, int(units.size()));
  if (o.progress) {
    std::cerr << fmt::format("rtb sweep: {} tasks ({} designs x {} seasons x {} hours), {} already done, {} worker{}{}\n",
                             s.tasks, design_count(c), c.seasons.size(), c.hours.size(), s.resumed, jobs,
                             jobs == 1 ? "" : "s", s.fast_path ? ", thermal superposition" : ", full solves");
  }
  std::vector<pid_t> pids;
  std::cout.flush();
  std::cerr.flush();
  for (int w = 0; w < jobs; ++w) {
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
      for (pid_t p : pids) kill(p, SIGKILL);
      throw ModelError("cannot start a sweep worker process (fork failed): lower --jobs");
    }
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed sweep takes its workers with it
      if (getppid() != parent) _exit(kExitInternal);
      const int rc = run_worker(c, journal, units, w, jobs, o.exact);
      std::cerr.flush();
      _exit(rc);
    }
    pids.push_back(pid);
  }
  long long last = s.resumed;
  auto last_print = Clock::now();
  int failed_code = 0, failed_worker = -1;
  std::size_t running = pids.size();
  while (running > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    for (std::size_t w = 0; w < pids.size(); ++w) {
      if (pids[w] <= 0) continue;
      int status = 0;
      if (waitpid(pids[w], &status, WNOHANG) == pids[w]) {
        pids[w] = 0;
        --running;
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : kExitInternal;
        if (code != 0 && failed_code == 0) {
          failed_code = code;
          failed_worker = int(w);
          for (pid_t p : pids) {
            if (p > 0) kill(p, SIGTERM);
          }
        }
      }
    }
    const long long now_done = journal.finished_count();
    const auto now = Clock::now();
    if (o.progress && (now_done != last || running == 0) &&
        (now - last_print > std::chrono::seconds(1) || running == 0 || now_done == s.tasks)) {
      const double el = std::chrono::duration<double>(now - t0).count();
      const double rate = double(now_done - s.resumed) / el;
      std::cerr << fmt::format("rtb sweep: {}/{} tasks done, {:.3g} tasks/s, {} left\n", now_done, s.tasks, rate,
                               duration(rate > 0 ? double(s.tasks - now_done) / rate : NAN));
      last = now_done;
      last_print = now;
    }
  }
  if (failed_code != 0) rethrow_worker_failure(failed_code, failed_worker);
  s.computed = journal.finished_count() - s.resumed;
  std::string table = results_header(c) + "\n";
  for (long long id = 0; id < s.tasks; ++id) table += journal.row(id) + "\n";
  s.table = o.out / "results.csv";
  write_file_atomic(s.table, table);
  if (c.plots) s.plots = write_sweep_plots(c, table, o.out);
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return s;
}

}  // namespace rtb::verify
