// Deterministic expansion of a campaign into tasks (docs/campaigns.md, "Tasks"): task id
// id = ((variant D + draw) S + season) H + hour over V variants, D = max(1, draws) draws, S seasons and H hours,
// so the tasks of one design (variant, draw) are contiguous and share one truth plant. A design's description
// is the base with the variant's overrides and then the draw's scatter applied at their key paths; the scatter
// is drawn from the counter-based generator (counter_draws.h) keyed by the seed with counter (draw index, stream
// of the key path): draw j is built unit j, with the same scatter at every season and hour and in every variant
// (common random numbers: a variant comparison sees the same units), so a task's drawn values depend on the seed
// and its id's draw index alone, never on the other axes, the number of draws, the other distributions or the
// worker that computes it.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/structure_spec.h"
#include "verify/campaigns/campaign_spec.h"

namespace rtb::verify {

struct CampaignTask {
  long long id = 0;
  int variant = 0, draw = -1;          // draw -1: the nominal design (a campaign without Monte Carlo draws)
  int design = 0;                      // variant D + max(draw, 0)
  std::string season;                  // parse_season key
  double hour = 0;                     // [h]
};

long long task_count(const CampaignSpec& c);
int design_count(const CampaignSpec& c);
CampaignTask task_of(const CampaignSpec& c, long long id);

// The standard variates of draw `draw` (normal N(0, 1) or uniform on (-1, 1)), one per distribution in their order.
std::vector<double> draw_variates(const CampaignSpec& c, int draw);

// The drawn values of a design at the distributions' key paths, in their order (empty without draws): the
// nominal (the variant's override, else the base's) plus spread z, or times (1 + spread z) when relative.
std::vector<double> design_draws(const CampaignSpec& c, int design);

// The description of a design as JSON text; throws ConfigError naming the variant or draw when the overrides or
// the drawn values make it invalid (the structure reader's message follows).
std::string design_description(const CampaignSpec& c, int design);

// The design's structure: design_description read, with the command line's --max-dof in force replacing its
// max_dof, and the checks that come before a model is built (bodies/structure_checks.h: coordinates, material
// ranges, the size against max_dof); a ConfigError names the variant and draw.
StructureSpec design_spec(const CampaignSpec& c, int design);

// The CSV header cells of the task parameters and their values for one task (numbers with 17 significant digits).
std::vector<std::string> task_parameter_header(const CampaignSpec& c);
std::vector<std::string> task_parameter_cells(const CampaignSpec& c, const CampaignTask& t);

}  // namespace rtb::verify
