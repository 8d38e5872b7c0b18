// Task expansion and design descriptions (see task_expansion.h).
#include "verify/campaigns/task_expansion.h"

#include <fmt/format.h>

#include "bodies/structure_checks.h"
#include "core/error.h"
#include "core/json_text.h"
#include "core/spec_json.h"
#include "verify/campaigns/counter_draws.h"

namespace rtb::verify {

namespace {
int draws_per_variant(const CampaignSpec& c) { return std::max(1, c.draws); }

std::string design_name(const CampaignSpec& c, int design) {
  const auto& variant = c.variants[std::size_t(design / draws_per_variant(c))];
  return c.draws > 0 ? fmt::format("variant {}, draw {}", variant.name, design % draws_per_variant(c))
                     : "variant " + variant.name;
}
}  // namespace

long long task_count(const CampaignSpec& c) {
  return (long long)design_count(c) * (long long)c.seasons.size() * (long long)c.hours.size();
}

int design_count(const CampaignSpec& c) { return int(c.variants.size()) * draws_per_variant(c); }

CampaignTask task_of(const CampaignSpec& c, long long id) {
  if (id < 0 || id >= task_count(c)) throw InternalError(fmt::format("task id {} outside the campaign", id));
  const long long H = (long long)c.hours.size(), S = (long long)c.seasons.size();
  CampaignTask t;
  t.id = id;
  t.hour = c.hours[std::size_t(id % H)];
  t.season = c.seasons[std::size_t((id / H) % S)];
  t.design = int(id / (H * S));
  t.variant = t.design / draws_per_variant(c);
  t.draw = c.draws > 0 ? t.design % draws_per_variant(c) : -1;
  return t;
}

std::vector<double> draw_variates(const CampaignSpec& c, int draw) {
  std::vector<double> z;
  for (const auto& d : c.distributions) {
    const auto stream = philox_stream_of(d.path);
    z.push_back(d.kind == DrawKind::Normal ? philox_normal(c.seed, std::uint64_t(draw), stream)
                                           : philox_symmetric_uniform(c.seed, std::uint64_t(draw), stream));
  }
  return z;
}

std::vector<double> design_draws(const CampaignSpec& c, int design) {
  std::vector<double> values;
  if (c.draws == 0) return values;
  const auto base = parse_json_text(c.base_json, c.base_origin);
  const auto& variant = c.variants[std::size_t(design / draws_per_variant(c))];
  const auto z = draw_variates(c, design % draws_per_variant(c));
  for (std::size_t k = 0; k < c.distributions.size(); ++k) {
    const auto& d = c.distributions[k];
    const nlohmann::json::json_pointer ptr(d.path);
    // The nominal value is the variant's (its override) when it sets this key path, else the base's.
    const double nominal = variant.overrides.contains(d.path) && variant.overrides[d.path].is_number()
                               ? variant.overrides[d.path].get<double>()
                               : base.at(ptr).get<double>();
    const double delta = d.spread * z[k];
    values.push_back(d.relative ? nominal * (1.0 + delta) : nominal + delta);
  }
  return values;
}

std::string design_description(const CampaignSpec& c, int design) {
  auto doc = parse_json_text(c.base_json, c.base_origin);
  const auto& variant = c.variants[std::size_t(design / draws_per_variant(c))];
  for (const auto& [key, value] : variant.overrides.items()) doc[nlohmann::json::json_pointer(key)] = value;
  const auto draws = design_draws(c, design);
  for (std::size_t k = 0; k < draws.size(); ++k) doc[nlohmann::json::json_pointer(c.distributions[k].path)] = draws[k];
  std::string text = doc.dump();
  try {
    parse_structure_spec(text, design_name(c, design));
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("axes.variants / monte_carlo: the description of ") + e.what() +
                      " (change the override or the distribution's spread)");
  }
  return text;
}

StructureSpec design_spec(const CampaignSpec& c, int design) {
  auto spec = parse_structure_spec(design_description(c, design), design_name(c, design));
  if (max_dof_override() > 0) spec.max_dof = max_dof_override();
  try {
    bodies::check_structure_spec(spec);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("axes.variants / monte_carlo: the design {}: {}", design_name(c, design), e.what()));
  }
  return spec;
}

std::vector<std::string> task_parameter_header(const CampaignSpec& c) {
  std::vector<std::string> h = {"task", "variant", "draw", "season", "hour"};
  for (const auto& d : c.distributions) h.push_back("draw:" + d.path);
  return h;
}

std::vector<std::string> task_parameter_cells(const CampaignSpec& c, const CampaignTask& t) {
  std::vector<std::string> cells = {std::to_string(t.id), c.variants[std::size_t(t.variant)].name,
                                    std::to_string(t.draw), t.season, fmt::format("{:.17g}", t.hour)};
  const auto draws = design_draws(c, t.design);
  for (std::size_t k = 0; k < c.distributions.size(); ++k) {
    cells.push_back(k < draws.size() ? fmt::format("{:.17g}", draws[k]) : "");
  }
  return cells;
}

}  // namespace rtb::verify
