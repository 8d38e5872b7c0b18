// `rtb modes`: natural frequencies and mode shapes of the truth plant, classified per plate (docs/modes.md),
// with the per-plate export the approximate model consumes (--out).
#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bodies/mode_classifier.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/mode_set_io.h"
#include "core/spec_json.h"
#include "verify/cli/cli_commands.h"
#include "verify/cli/cli_options.h"

namespace rtb::verify {

void add_modes_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("modes", "Natural frequencies and mode shapes of the truth plant, classified per plate");
  struct Options {
    std::string config, plate, out;
    int count = 20;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  add_config_option(cmd, opt->config);
  cmd->add_option("--count", opt->count, "Number of lowest modes (rigid-body modes included)")->capture_default_str();
  cmd->add_option("--plate", opt->plate, "Classify and export only this plate; default: every plate");
  add_json_flag(cmd, opt->json);
  cmd->add_option("--out", opt->out, "Folder for the per-plate exports (<plate>_modes.json/.csv, <plate>_mode_nodes.csv)");
  cmd->callback([opt] {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    const auto spec = load_spec_or_default(opt->config);
    if (spec.plates.empty()) throw ConfigError("the description has no plates to classify modes on");
    std::vector<int> plates;
    if (opt->plate.empty()) {
      for (int k = 0; k < int(spec.plates.size()); ++k) plates.push_back(k);
    } else {
      for (int k = 0; k < int(spec.plates.size()); ++k)
        if (spec.plates[k].name == opt->plate) plates.push_back(k);
      if (plates.empty()) throw ConfigError("--plate " + opt->plate + ": the description has no plate of that name");
    }
    if (opt->count < 1) throw ConfigError("--count must be at least 1");
    if (!opt->out.empty()) ensure_output_dir(opt->out);
    bodies::TruthPlant plant(bodies::build_structure_model(spec));
    std::cerr << "rtb modes: " << plant.dof() << " degrees of freedom, " << opt->count << " modes...\n";
    bodies::ModalOptions mo;
    mo.count = opt->count;
    const auto modes = bodies::analyse_modes(plant, mo);
    const auto& model = plant.model();
    std::vector<std::vector<bodies::PlateModeMeasures>> classes;
    for (int k : plates) classes.push_back(bodies::classify_plate_modes(model, k, modes));
    if (!opt->out.empty()) {
      for (std::size_t i = 0; i < plates.size(); ++i) write_mode_set(bodies::plate_mode_set(model, plates[i], modes, classes[i]), opt->out);
    }
    const double total = std::chrono::duration<double>(clock::now() - t0).count();
    const int nm = int(modes.frequencies_hz.size());
    if (opt->json) {
      nlohmann::json out;
      out["dof"] = modes.dof;
      out["modes"] = nlohmann::json::array();
      for (int j = 0; j < nm; ++j) {
        nlohmann::json c = nlohmann::json::object();
        for (std::size_t i = 0; i < plates.size(); ++i) c[spec.plates[plates[i]].name] = mode_class_name(classes[i][j].cls);
        out["modes"].push_back({{"index", j + 1}, {"frequency_hz", modes.frequencies_hz[j]}, {"class", c}});
      }
      out["rigid_body_modes"] = modes.rigid_body_modes;
      out["timing_s"] = total;
      std::cout << out.dump(1) << "\n";
      return;
    }
    std::cout << "structure: " << spec.name << ", " << modes.dof << " degrees of freedom, " << modes.rigid_body_modes
              << " rigid-body modes (omega^2 < " << std::scientific << std::setprecision(2) << modes.rigid_threshold
              << " rad^2/s^2)\n\n  mode   frequency [Hz]";
    for (int k : plates) std::cout << "  " << std::setw(16) << spec.plates[k].name;
    std::cout << "\n";
    for (int j = 0; j < nm; ++j) {
      std::cout << std::setw(6) << j + 1 << std::setw(17) << std::fixed << std::setprecision(4) << modes.frequencies_hz[j];
      for (std::size_t i = 0; i < plates.size(); ++i) {
        std::string name = mode_class_name(classes[i][j].cls);
        if (classes[i][j].repeats) name += " of " + std::to_string(classes[i][j].repeats);
        std::cout << "  " << std::setw(16) << name;
      }
      std::cout << "\n";
    }
    std::cout << std::fixed << std::setprecision(3) << "\ntiming: stiffness and mass " << modes.assemble_seconds
              << " s, eigensolver " << modes.solve_seconds << " s, total " << total << " s; largest residual "
              << std::scientific << std::setprecision(1) << modes.max_residual << " of the stiffness scale\n";
  });
}

}  // namespace rtb::verify
