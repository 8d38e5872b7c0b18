// `rtb calibrate`: the calibration table of the description's antenna against every figure the source paper
// prints about its lower-left plate (verify/paper/paper_calibration.h, docs/paper-calibration.md).
#include <iostream>

#include "bodies/structure_model.h"
#include "core/spec_json.h"
#include "verify/cli/cli_commands.h"
#include "verify/cli/cli_options.h"
#include "verify/paper/paper_calibration.h"

namespace rtb::verify {

void add_calibrate_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("calibrate", "Compare the antenna with every figure the paper prints (Table 1, "
                                               "equinox deformation, adjustment)");
  struct Options {
    std::string config, plate = "lower_left";
    int adjustments = 5;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  add_config_option(cmd, opt->config);
  cmd->add_option("--plate", opt->plate, "The plate compared with the paper's lower-left plate")->capture_default_str();
  cmd->add_option("--adjustments", opt->adjustments, "Adjustments of the LQR loop")->check(CLI::Range(1, 50))
      ->capture_default_str();
  add_json_flag(cmd, opt->json, "Print one JSON object instead of the Markdown table");
  cmd->callback([opt] {
    const auto spec = load_spec_or_default(opt->config);
    bodies::TruthPlant plant(bodies::build_structure_model(spec));
    bodies::StaticSolver solver(plant);
    std::cerr << "rtb calibrate: " << plant.dof() << " degrees of freedom; nodal influence, equinox case, "
              << "adjustment...\n";
    const auto c = paper_calibration(plant, solver, opt->plate, opt->adjustments);
    if (opt->json) std::cout << calibration_json(c).dump(1) << "\n";
    else std::cout << calibration_markdown(c);
  });
}

}  // namespace rtb::verify
