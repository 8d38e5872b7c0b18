// `rtb sweep` on the default antenna (docs/campaigns.md): the results table is a pure function of the campaign
// (byte-identical with one and two worker processes, and after a sweep killed midway is restarted), and the
// thermal superposition fast path matches full truth-plant solves within its derived tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <fmt/format.h>

#include "bodies/deployment.h"
#include "bodies/static_solver.h"
#include "core/error.h"
#include "core/spec_json.h"
#include "verify/campaigns/campaign_spec.h"
#include "verify/campaigns/design_runner.h"
#include "verify/campaigns/sweep_runner.h"
#include "verify/campaigns/task_expansion.h"
#include "verify/campaigns/thermal_superposition.h"
#include "verify/thermal/thermal_load.h"
#include "tests/source_dir.h"

namespace rtb::verify {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch(const std::string& name) {
  const auto p = fs::temp_directory_path() / ("rtb_campaign_test_" + std::to_string(getpid())) / name;
  fs::remove_all(p);
  return p;
}

// 16 tasks: 2 variants x 2 Monte Carlo draws x 4 hours of the equinox (4 designs, so two workers get two each); the
// same campaign the MPI test runs under mpirun (tests/verify/run_sweep_mpi.cmake).
const fs::path kCampaign16File = rtb::test::source_dir() / "tests/verify/data/campaign_sixteen.json";

SweepSummary sweep(const CampaignSpec& c, const std::string& text, const fs::path& out, int jobs, bool exact = false) {
  SweepOptions o;
  o.out = out;
  o.jobs = jobs;
  o.exact = exact;
  o.progress = false;
  return run_sweep(c, text, o);
}

TEST(CampaignSweep, SameTableForAnyJobsAndAfterARestart) {
  const std::string kCampaign16 = slurp(kCampaign16File);
  const auto c = parse_campaign(kCampaign16, kCampaign16File.string(), kCampaign16File.parent_path());
  ASSERT_EQ(task_count(c), 16);
  const auto out = scratch("jobs1"), out2 = scratch("jobs2");
  const auto one = sweep(c, kCampaign16, out, 1);
  EXPECT_EQ(one.computed, 16);
  const std::string table = slurp(one.table);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 17);  // header + one row per task
  const auto two = sweep(c, kCampaign16, out2, 2);
  EXPECT_EQ(slurp(two.table), table);
  // A sweep killed midway: its journal holds the rows finished before the kill (each written atomically), the
  // others are missing. Remove the rows of tasks 3 ... 12 and the table, as a kill after three tasks would leave.
  for (const auto& e : fs::directory_iterator(out / "journal" / "tasks")) {
    const std::string n = e.path().filename().string();
    const int id = std::stoi(n.substr(5, 8));
    if (id >= 3 && id <= 12) fs::remove(e.path());
  }
  fs::remove(out / "results.csv");
  const auto resumed = sweep(c, kCampaign16, out, 2);
  EXPECT_EQ(resumed.resumed, 6);
  EXPECT_EQ(resumed.computed, 10);
  EXPECT_EQ(slurp(resumed.table), table);
  // A finished sweep is not rerun.
  const auto again = sweep(c, kCampaign16, out, 1);
  EXPECT_EQ(again.computed, 0);
  EXPECT_EQ(slurp(again.table), table);
  fs::remove_all(scratch(""));
}

TEST(CampaignSweep, AnotherCampaignInTheSameFolderIsRefused) {
  const std::string a = R"({"name": "a", "axes": {"hours": [12]}, "outputs": {"plots": false}})";
  const std::string b = R"({"name": "b", "axes": {"hours": [12]}, "outputs": {"plots": false}})";
  const auto out = scratch("other");
  sweep(parse_campaign(a, "a", "."), a, out, 1);
  EXPECT_THROW(sweep(parse_campaign(b, "b", "."), b, out, 1), ConfigError);
  fs::remove_all(scratch(""));
}

// analyses.deployment: each row of a design carries the figures of the design's own deployment sequence, the run
// `rtb deploy` makes (bodies/deployment.h), the same on every row (the deployment depends on neither season nor
// hour). A contract, so the cells are compared as text at the table's 9 significant digits; both sides run the same
// deterministic code on the same description (the adaptive integrator takes the same steps), so equality is exact.
TEST(CampaignDeployment, EveryRowCarriesTheDesignsDeploymentFigures) {
  const std::string text = R"({"name": "dep", "axes": {"hours": [0, 12]}, "analyses": {"deployment": {}},
    "outputs": {"plots": false}})";
  const auto c = parse_campaign(text, "dep", ".");
  const auto header = figure_header(c);
  DesignRunner runner(c, 0, false);
  const auto r0 = runner.figures(task_of(c, 0)), r1 = runner.figures(task_of(c, 1));
  ASSERT_EQ(r0.size(), header.size());
  auto at = [&](const std::vector<std::string>& row, const std::string& key) {
    const auto it = std::find(header.begin(), header.end(), key);
    if (it == header.end()) throw InternalError("no column " + key);
    return row[std::size_t(it - header.begin())];
  };
  bodies::DeploymentOptions o;
  o.contact_is_error = false;
  const auto direct = bodies::DeploymentModel(default_antenna_spec()).run(o);
  double last = 0, rms = 0;
  int latched = 0;
  for (const auto& h : direct.hinges) {
    if (h.lock_time >= 0) ++latched, last = std::max(last, h.lock_time);
  }
  for (const auto& p : direct.plates) rms = std::max(rms, p.deployed_rms);
  for (const auto* row : {&r0, &r1}) {
    EXPECT_EQ(at(*row, "dep_hinges"), std::to_string(direct.hinges.size()));
    EXPECT_EQ(at(*row, "dep_latched"), std::to_string(latched));
    EXPECT_EQ(at(*row, "dep_last_lock_s"), fmt::format("{:.9g}", last));
    EXPECT_EQ(at(*row, "dep_max_deployed_rms_um"), fmt::format("{:.9g}", rms * 1e6));
    EXPECT_EQ(at(*row, "dep_min_clearance_mm"), fmt::format("{:.9g}", direct.clearance.min_clearance * 1e3));
    EXPECT_EQ(at(*row, "dep_contact"), direct.clearance.contact ? "1" : "0");
  }
  // The thermal figures still differ between the hours (eclipse and noon), the deployment's do not.
  EXPECT_NE(at(r0, "rms_um"), at(r1, "rms_um"));
  // A base description without a deployment section cannot take the analysis: exit 2 naming the key.
  try {
    parse_campaign(R"({"name": "d", "base": "ss_plate_uniform.json", "analyses": {"deployment": {}}})", "d",
                   rtb::test::source_dir() / "examples/validation");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("analyses.deployment"), std::string::npos) << e.what();
  }
}

// The fast path against full solves over the equinox day. u(ell) = G ell + q(ell) + O(|ell|^3), q quadratic
// (the co-rotational elements' geometric nonlinearity). Superposition reproduces G exactly on the basis' span, so
// its error is e_j = q(ell_j) - sum_k c_jk q(b_k) plus the truncation G (ell_j - P ell_j). The quadratic term is
// measured by doubling the load: u(2 ell) - 2 u(ell) = 2 q(ell) + O(|ell|^3), so |q(ell)| = |u(2 ell) - 2 u(ell)| / 2,
// and the bound is |e_j| <= |q(ell_j)| + sum_k |c_jk| |q(b_k)| + |G (ell_j - P ell_j)|, the last estimated by
// |u_j| rho (rho: the largest relative load residual of the truncation; |G| is attained by the smooth loads of
// real cases, whose response ratio |u_j| / |ell_j| it is), with a factor 2 for the cubic remainder.
TEST(CampaignFastPath, MatchesFullSolvesWithinTheQuadraticBound) {
  bodies::TruthPlant plant(bodies::build_structure_model(default_antenna_spec()));
  bodies::StaticSolver solver(plant);
  const auto& model = plant.model();
  std::vector<double> hours;
  for (int h = 0; h < 24; ++h) hours.push_back(h);
  const auto tcase = make_thermal_case(model, {});
  const double stress_free = stress_free_temperature(model, tcase);
  const auto day = thermal_fields(tcase, hours);
  std::vector<bodies::ModelLoadCase> loads;
  for (std::size_t h = 0; h < hours.size(); ++h) loads.push_back(thermal_load_case(model, day.steps[h], stress_free, "h"));
  const auto fast = superpose_thermal_cases(solver, loads);
  ASSERT_GT(fast.rank, 0);
  // Eckart-Young: |ell_j - P ell_j| <= s_{r+1} <= 1e-4 s_1 (the default threshold) and s_1 <= |L|_F, so relative
  // to the smallest case load the residual is at most 1e-4 |L|_F / min_j |ell_j|.
  double frobenius2 = 0, smallest = INFINITY;
  for (const auto& lc : loads) {
    const double n = thermal_load_vector(lc).norm();
    frobenius2 += n * n;
    smallest = std::min(smallest, n);
  }
  EXPECT_LE(fast.largest_projection_residual, 1e-4 * std::sqrt(frobenius2) / smallest);
  EXPECT_LT(fast.rank, 24);  // the day's 24 load patterns are not independent at that threshold
  auto doubled = [](bodies::ModelLoadCase lc) {
    lc.node_dT_mean *= 2.0;
    lc.node_dT_diff *= 2.0;
    lc.beam_dT *= 2.0;
    return lc;
  };
  auto quadratic = [&](const bodies::ModelLoadCase& lc, const Eigen::MatrixX3d& u) {
    return (solver.solve(doubled(lc)).displacement - 2.0 * u).norm() / 2.0;
  };
  std::vector<double> qb;
  for (const auto& b : fast.basis) qb.push_back(quadratic(b, solver.solve(b).displacement));
  double worst_ratio = 0;
  for (std::size_t j = 0; j < loads.size(); ++j) {
    const Eigen::MatrixX3d full = solver.solve(loads[j]).displacement;
    double bound = quadratic(loads[j], full) + full.norm() * fast.largest_projection_residual;
    for (int k = 0; k < fast.rank; ++k) bound += std::abs(fast.coefficients(k, Eigen::Index(j))) * qb[std::size_t(k)];
    const double err = (fast.displacement(Eigen::Index(j)) - full).norm();
    EXPECT_LE(err, 2.0 * bound) << "hour " << hours[j];
    worst_ratio = std::max(worst_ratio, err / full.norm());
  }
  std::cout << "singular values / s_1:";
  for (Eigen::Index k = 0; k < fast.singular_values.size(); ++k) std::cout << " " << fast.singular_values(k) / fast.singular_values(0);
  std::cout << "\nthermal superposition: rank " << fast.rank << " of 24 cases, largest relative error " << worst_ratio
            << "\n";
}

}  // namespace
}  // namespace rtb::verify
