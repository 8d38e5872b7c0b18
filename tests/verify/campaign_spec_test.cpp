// The campaign description and its task expansion (docs/campaigns.md): strict reading with key paths in the
// messages, the counter-based draws' distribution, and the expansion's one-to-one map from task ids to the axes.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <nlohmann/json.hpp>
#include <tuple>

#include "core/error.h"
#include "verify/campaigns/campaign_spec.h"
#include "verify/campaigns/counter_draws.h"
#include "verify/campaigns/task_expansion.h"

namespace rtb::verify {
namespace {

CampaignSpec parse(const std::string& text) { return parse_campaign(text, "test.json", "."); }

void expect_config_error(const std::string& text, const std::string& needle) {
  try {
    parse(text);
    FAIL() << "no ConfigError for " << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(CampaignSpec, DefaultsAndAxes) {
  const auto c = parse(R"({"name": "n", "axes": {"seasons": ["equinox", "winter"], "hours": {"from": 0, "to": 22, "step": 2},
    "variants": [{"name": "a"}, {"name": "b", "overrides": {"/beam_materials/m55j_box/wall_m": 0.004}}]}})");
  EXPECT_EQ(c.hours.size(), 12u);  // 0, 2, ..., 22
  EXPECT_DOUBLE_EQ(c.hours.back(), 22.0);
  EXPECT_EQ(c.variants.size(), 2u);
  EXPECT_EQ(task_count(c), 2 * 2 * 12);
  EXPECT_FALSE(c.adjustment.enabled);
}

TEST(CampaignSpec, ErrorsNameTheKeyPath) {
  expect_config_error(R"({"name": "n", "axis": {}})", "axis");
  expect_config_error(R"({"name": "n", "axes": {"hours": [12, 24]}})", "axes.hours[1]");
  expect_config_error(R"({"name": "n", "axes": {"seasons": ["spring"]}})", "axes.seasons[0]");
  expect_config_error(R"({"name": "n", "axes": {"variants": [{"name": "v", "overrides": {"/beam_materials/nothing": 1}}]}})",
                      "axes.variants[0].overrides./beam_materials/nothing");
  expect_config_error(R"({"name": "n", "monte_carlo": {"draws": 3}})", "monte_carlo.distributions");
  expect_config_error(R"({"name": "n", "monte_carlo": {"draws": 3, "distributions": [{"path": "/name", "sd": 1}]}})",
                      "monte_carlo.distributions[0].path");
  expect_config_error(R"({"name": "n", "analyses": {"adjustment": {"plate": "nowhere"}}})", "analyses.adjustment.plate");
  expect_config_error(R"({"name": "n", "analyses": {"adjustment": {"model": "table1"}}})", "analyses.adjustment.model");
}

TEST(CampaignSpec, InvalidDesignIsConfigError) {
  // A thickness of zero passes the key-path check but not the structure reader: the design names its variant.
  const auto c = parse(R"({"name": "n", "axes": {"variants": [{"name": "flat", "overrides":
    {"/plate_materials/reflector_sandwich/face/thickness_m": -1}}]}})");
  try {
    design_description(c, 0);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("variant flat"), std::string::npos) << e.what();
  }
}

// Philox-4x32-10 passes BigCrush (Salmon et al. 2011), so the sample moments of n draws follow the central limit
// theorem: the mean of N(0, 1) draws has standard error 1/sqrt(n), the variance sqrt(2/n); a uniform on (-1, 1)
// has variance 1/3 with standard error sqrt(4/45 / n) of its sample variance (fourth moment 1/5). Each bound is
// 5 standard errors (a false alarm once in 1.7 million runs, and the draws are fixed, so the test is exact).
TEST(CampaignDraws, MomentsAndIndependence) {
  const int n = 20000;
  double m = 0, v = 0, um = 0, uv = 0, cross = 0;
  for (int k = 0; k < n; ++k) {
    const double z = philox_normal(42, std::uint64_t(k), 0), w = philox_normal(42, std::uint64_t(k), 1);
    const double u = philox_symmetric_uniform(42, std::uint64_t(k), 2);
    m += z;
    v += z * z;
    um += u;
    uv += u * u;
    cross += z * w;
  }
  m /= n, v /= n, um /= n, uv /= n, cross /= n;
  EXPECT_LT(std::abs(m), 5.0 / std::sqrt(n));
  EXPECT_LT(std::abs(v - 1.0), 5.0 * std::sqrt(2.0 / n));
  EXPECT_LT(std::abs(um), 5.0 * std::sqrt(1.0 / 3.0 / n));
  EXPECT_LT(std::abs(uv - 1.0 / 3.0), 5.0 * std::sqrt(4.0 / 45.0 / n));
  EXPECT_LT(std::abs(cross), 5.0 / std::sqrt(n));  // two streams: correlation of independent N(0,1), s.e. 1/sqrt(n)
  // A different seed is a different sequence (equal doubles would be a 2^-53 coincidence).
  EXPECT_NE(philox_normal(42, 7, 0), philox_normal(43, 7, 0));
}

TEST(CampaignTasks, ExpansionIsOneToOneAndDesignsAreContiguous) {
  const auto c = parse(R"({"name": "n", "axes": {"seasons": ["equinox", "summer", "winter"], "hours": [0, 6, 12, 18, 21],
    "variants": [{"name": "a"}, {"name": "b"}]},
    "monte_carlo": {"seed": 9, "draws": 3, "distributions": [{"path": "/beam_materials/m55j_box/cte_per_K", "sd": 1e-7}]}})");
  const long long n = task_count(c);
  ASSERT_EQ(n, 2 * 3 * 3 * 5);
  std::set<std::tuple<int, int, std::string, double>> seen;
  int last_design = 0;
  for (long long id = 0; id < n; ++id) {
    const auto t = task_of(c, id);
    EXPECT_EQ(t.id, id);
    EXPECT_TRUE(seen.insert({t.variant, t.draw, t.season, t.hour}).second) << "task " << id << " repeats";
    EXPECT_GE(t.design, last_design);  // a design's tasks are contiguous
    last_design = t.design;
  }
  EXPECT_EQ((long long)seen.size(), n);
  // The same draw at every season and hour of a design (a built unit: tasks 15 and 29 are design 1's first and
  // last), different draws between designs (equal doubles from two Philox blocks: a 2^-53 coincidence).
  EXPECT_EQ(task_of(c, 15).design, 1);
  EXPECT_EQ(task_of(c, 29).design, 1);
  EXPECT_EQ(task_parameter_cells(c, task_of(c, 15)).back(), task_parameter_cells(c, task_of(c, 29)).back());
  EXPECT_NE(design_draws(c, 1), design_draws(c, 2));
}

// A task's drawn values depend on the seed and its draw index alone: the same (variant, draw, season, hour) in a
// campaign with other seasons, hours, variants before it, more draws and another distribution listed first gets
// bit-identical values, and a relative spread scales the same variate in every variant (common random numbers).
// The numbers are exact (a counter-based generator has no state), so the comparisons are equalities.
TEST(CampaignTasks, ATasksDrawDoesNotDependOnTheOtherAxes) {
  const std::string cte = R"({"path": "/beam_materials/m55j_box/cte_per_K", "sd": 1e-7})";
  const std::string wall = R"({"path": "/beam_materials/m55j_box/wall_m", "distribution": "uniform",
                                "half_width": 0.05, "relative": true})";
  const auto small = parse(R"({"name": "n", "axes": {"hours": [12], "variants": [{"name": "a"}]},
    "monte_carlo": {"seed": 5, "draws": 3, "distributions": [)" + cte + "," + wall + "]}}");
  const auto large = parse(R"({"name": "n", "axes": {"seasons": ["winter", "equinox"], "hours": [0, 12, 18],
    "variants": [{"name": "b", "overrides": {"/beam_materials/m55j_box/wall_m": 0.004}}, {"name": "a"}]},
    "monte_carlo": {"seed": 5, "draws": 7, "distributions": [{"path": "/plate_materials/reflector_sandwich/face/thickness_m",
    "sd": 1e-6}, )" + wall + "," + cte + "]}}");
  auto find = [](const CampaignSpec& c, const CampaignTask& t) {
    for (long long id = 0; id < task_count(c); ++id) {
      const auto u = task_of(c, id);
      if (c.variants[std::size_t(u.variant)].name == "a" && u.draw == t.draw && u.season == t.season && u.hour == t.hour)
        return u;
    }
    throw InternalError("task not found");
  };
  for (long long id = 0; id < task_count(small); ++id) {
    const auto t = task_of(small, id);
    const auto u = find(large, t);
    EXPECT_NE(u.id, t.id);  // another task id and design in the larger campaign
    const auto a = design_draws(small, t.design), b = design_draws(large, u.design);
    ASSERT_EQ(a.size(), 2u);
    ASSERT_EQ(b.size(), 3u);
    EXPECT_EQ(a[0], b[2]) << "cte, draw " << t.draw;   // bit-identical
    EXPECT_EQ(a[1], b[1]) << "wall, draw " << t.draw;
    // Variant b (design t.draw of the larger campaign) overrides the wall with 4 mm: the same relative variate
    // scales it as it scales the base's nominal in variant a. Each ratio is two roundings of a number near 1.
    const double z = draw_variates(small, t.draw)[1], base_wall = nlohmann::json::parse(small.base_json)
        .at(nlohmann::json::json_pointer("/beam_materials/m55j_box/wall_m")).get<double>();
    EXPECT_NEAR(a[1] / base_wall, 1.0 + 0.05 * z, 1e-15);
    EXPECT_NEAR(design_draws(large, t.draw)[1] / 0.004, 1.0 + 0.05 * z, 1e-15);
  }
  // Different draws and a different seed are different units.
  EXPECT_NE(draw_variates(small, 0), draw_variates(small, 1));
  auto reseeded = small;
  reseeded.seed = 6;
  EXPECT_NE(draw_variates(small, 2), draw_variates(reseeded, 2));
  // A key path scattered twice is refused, naming it.
  expect_config_error(R"({"name": "n", "monte_carlo": {"draws": 2, "distributions": [)" + cte + "," + cte + "]}}",
                      "monte_carlo.distributions[1].path");
}

}  // namespace
}  // namespace rtb::verify
