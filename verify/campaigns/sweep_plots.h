// The summary plots of a sweep (render/line_plot.h), from its results table: surface RMS against the hour for
// each season (the whole antenna about its best-fit paraboloid; with an adjustment analysis the adjusted panel
// before and after adjustment), mean over the Monte Carlo draws of the first variant; the same for each variant
// in the first season (the variant comparison); and with draws the empirical distribution of the figure
// of each draw's worst case over the seasons and hours (fraction of draws at or below each value).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "verify/campaigns/campaign_spec.h"

namespace rtb::verify {

// `table`: results.csv's text. Writes rms_vs_hour.png, variants.png (more than one variant) and
// monte_carlo.png (more than one draw) in `dir`; returns their paths.
std::vector<std::filesystem::path> write_sweep_plots(const CampaignSpec& c, const std::string& table,
                                                     const std::filesystem::path& dir);

}  // namespace rtb::verify
