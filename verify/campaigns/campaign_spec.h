// The campaign description of `rtb sweep` (docs/campaigns.md): a base structure description, the axes of the
// sweep (seasons, hours of the day, named design variants as key-path overrides of the description, Monte Carlo
// draws of description values from stated distributions with a seed), the analyses run per task (thermal
// deformation on the truth plant, surface error with Ruze's gain loss, closed-loop shape adjustment with a
// controller designed on an approximate model, optionally the deployment sequence) and the outputs. Read strictly: an unknown key or a bad value is
// a ConfigError naming its key path ("axes.variants[1].overrides./plates/0/divisions") and the fix.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "verify/adjustment/model_key.h"

namespace rtb::verify {

// One named design: values of the description replaced at JSON-pointer key paths (RFC 6901, "/a/0/b").
struct CampaignVariant {
  std::string name;
  nlohmann::json overrides = nlohmann::json::object();  // key path -> new value
};

enum class DrawKind { Normal, Uniform };

// A Monte Carlo scatter of one numeric description value: normal (sd = `spread`) or uniform on
// [-spread, +spread] about the nominal value, absolute or, with `relative`, as a fraction of the nominal value.
struct CampaignDistribution {
  std::string path;                // JSON pointer into the description
  DrawKind kind = DrawKind::Normal;
  double spread = 0;
  bool relative = false;
};

struct AdjustmentAnalysis {
  bool enabled = false;
  std::string plate = "lower_left";  // a plate of the description or "all"
  std::string controller = "lqr";    // lqr | pi | mpi | lsq
  ModelKey model = ModelKey::Measured;  // any but Table1; its text key only in the JSON file
  int steps = 5;
  bool unlimited_stroke = false;
  double rho = 1e-2;                 // LQR price of force (ControllerSettings::lqr_rho)
};

// analyses.deployment: the deployment sequence of each design (bodies/deployment.h, as `rtb deploy`), once per
// design (it depends on neither season nor hour), its figures repeated on each of the design's rows.
struct DeploymentAnalysis {
  bool enabled = false;
  bool sweep_check = true;           // the plate-plate clearance along the trajectory (contact is a column, not an error)
};

struct CampaignSpec {
  std::string name;
  std::string base_json;                     // the base description's JSON text
  std::string base_origin;                   // "the embedded default antenna" or the file's path
  std::vector<std::string> seasons;          // parse_season keys, in the order given
  std::vector<double> hours;                 // local solar time [h], each in [0, 24)
  std::vector<CampaignVariant> variants;     // at least one ("baseline" with no override by default)
  unsigned long long seed = 1;
  int draws = 0;                             // Monte Carlo draws per variant; 0: the nominal design only
  std::vector<CampaignDistribution> distributions;
  bool thermal_steady = false;               // analyses.thermal.method "steady" (default "transient")
  double ruze_frequency_hz = 60e9;           // analyses.surface.ruze_ghz
  AdjustmentAnalysis adjustment;
  DeploymentAnalysis deployment;
  bool plots = true;                         // outputs.plots
  bool fast_path = true;                     // outputs.fast_path: thermal superposition when no adjustment needs full solves
  double fast_path_tolerance = 1e-4;         // outputs.fast_path_tolerance: its SVD truncation s_{r+1} / s_1
};

// Reads a campaign; `origin` names it in messages, `base_dir` resolves a relative "base" file. Throws ConfigError
// naming the key path.
CampaignSpec parse_campaign(const std::string& json_text, const std::string& origin,
                            const std::filesystem::path& base_dir);
CampaignSpec load_campaign(const std::filesystem::path& file);

}  // namespace rtb::verify
