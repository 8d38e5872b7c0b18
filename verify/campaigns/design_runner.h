// The tasks of one design of a campaign (docs/campaigns.md, "Figures"): the design's truth plant factorised
// once, the thermal fields of each season computed once for all the campaign's hours (verify/thermal/thermal_load.h),
// then per task the thermal deformation (a full solve, or the superposition fast path of
// thermal_superposition.h), the whole antenna's surface error (verify/surface/surface_error.h) with Ruze's gain loss
// (verify/surface/ruze_loss.h) and, when the campaign asks for it, the closed-loop shape adjustment of one plate or the
// whole antenna (verify/adjustment/adjustment_campaign.h; the influence is measured once per design, about the design's
// first season and hour) and the deployment sequence (bodies/deployment.h, once per design: it depends on neither
// season nor hour). Every figure is a pure function of the campaign and the task id.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "verify/campaigns/campaign_spec.h"
#include "verify/campaigns/task_expansion.h"

namespace rtb::verify {

// The CSV header cells of the figures (after the task parameters).
std::vector<std::string> figure_header(const CampaignSpec& c);

class DesignRunner {
 public:
  // `exact`: full solves for every thermal case even where the fast path applies.
  DesignRunner(const CampaignSpec& c, int design, bool exact);
  ~DesignRunner();
  DesignRunner(const DesignRunner&) = delete;
  DesignRunner& operator=(const DesignRunner&) = delete;

  // The figure cells of a task of this design (InternalError for a task of another design).
  std::vector<std::string> figures(const CampaignTask& task);
  bool fast_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rtb::verify
