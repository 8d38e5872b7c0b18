// `rtb model` and `rtb compare`: the paper's approximate model of one plate beside the modal-flexibility model
// and the truth plant's measured influence matrix, and the paper's Table 2 procedure (forced cases, nodal
// displacements of each model against the truth plant).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/spec_json.h"
#include "reflector/fit_choice.h"
#include "reflector/mode_selection.h"
#include "reflector/model_json.h"
#include "reflector/transfer_matrix.h"
#include "verify/cli/cli_commands.h"
#include "verify/cli/cli_options.h"
#include "verify/paper/plate_comparison.h"
#include "verify/paper/plate_models.h"

namespace rtb::verify {

namespace {

struct ModelOptions {
  std::string config, plate, method = "paper", modes, selection = "paper", fit = "paper";
  int count = 40;
  bool json = false;
};

void add_common(CLI::App* cmd, ModelOptions& o) {
  add_config_option(cmd, o.config);
  cmd->add_option("--plate", o.plate, "Plate to model (compare: or all)")->required();
  cmd->add_option("--count", o.count, "Lowest modes of the whole structure to export (default 40)")
      ->check(CLI::Range(1, 400));
  cmd->add_option("--modes", o.modes, "Modes for the paper's method, e.g. 1,2,5,6,8,9,10,12 (default: --selection)");
  cmd->add_option("--selection", o.selection,
                  "Paper's method without --modes: paper (the lowest N = S bending/torsion modes, default) | auto "
                  "(every bending/torsion mode)")
      ->check(CLI::IsMember({"paper", "auto"}));
  cmd->add_option("--fit", o.fit,
                  "Surface fit of the paper's method: paper (total degree 5, default) | auto | degree:N | "
                  "total-degree:N");
  add_json_flag(cmd, o.json);
}

struct Built {
  StructureSpec spec;
  std::unique_ptr<bodies::TruthPlant> plant;
  std::unique_ptr<bodies::StaticSolver> solver;
  PlateModels pm;
};

std::optional<std::vector<int>> paper_modes(const ModelOptions& o) {
  if (o.modes.empty()) return std::nullopt;
  return reflector::parse_mode_list(o.modes);
}

reflector::PaperModelOptions paper_options(const ModelOptions& o) {
  reflector::PaperModelOptions p;
  p.selection = o.selection == "auto" ? reflector::ModeSelectionRule::AllClassified
                                      : reflector::ModeSelectionRule::PaperProcedure;
  p.fit = reflector::parse_fit_choice(o.fit);
  return p;
}

// The plant and its solver; `plate` must name a plate of the description unless `any_plate`.
Built build_plant(const ModelOptions& o, bool any_plate) {
  Built b;
  b.spec = load_spec_or_default(o.config);
  if (!any_plate && !b.spec.find_plate(o.plate)) {
    throw ConfigError("--plate " + o.plate + ": the description has no such plate");
  }
  b.plant = std::make_unique<bodies::TruthPlant>(bodies::build_structure_model(b.spec));
  b.solver = std::make_unique<bodies::StaticSolver>(*b.plant);
  return b;
}

Built build(const ModelOptions& o) {
  const auto modes = paper_modes(o);
  const auto paper = paper_options(o);  // bad --fit is reported before the plant is built
  Built b = build_plant(o, false);
  std::cerr << "rtb: modes, approximate models and measured influence matrix of " << o.plate << "\n";
  b.pm = build_plate_models(*b.plant, *b.solver, o.plate, o.count, modes, paper);
  return b;
}

void print_matrix(const Eigen::MatrixXd& Z, double scale) {
  for (Eigen::Index i = 0; i < Z.rows(); ++i) {
    for (Eigen::Index j = 0; j < Z.cols(); ++j) std::cout << std::setw(11) << std::setprecision(4) << Z(i, j) * scale;
    std::cout << "\n";
  }
}

const Eigen::MatrixXd& method_matrix(const PlateModels& pm, const std::string& method) {
  if (method == "paper") return pm.paper.Z;
  if (method == "modal") return pm.modal.Z;
  if (method == "modal_pair") return pm.modal_pair;
  if (method == "modal_residual") return pm.modal_residual;
  if (method == "modal_stroke") {
    if (pm.modal_stroke.size() == 0) {
      throw ConfigError("--method modal_stroke: the exported modes do not move every stack independently; raise --count");
    }
    return pm.modal_stroke;
  }
  if (method == "modal_residual_nodal") return pm.modal_residual_nodal;
  if (method == "measured_nodal") return pm.measured_nodal;
  return pm.measured;
}

}  // namespace

void add_model_commands(CLI::App& root) {
  auto* model = root.add_subcommand("model", "The paper's approximate model of a plate (or a modal or measured one)");
  auto mo = std::make_shared<ModelOptions>();
  add_common(model, *mo);
  const std::vector<std::string> methods = {"paper",        "modal",          "modal_pair",          "modal_residual",
                                            "modal_stroke", "measured",       "modal_residual_nodal", "measured_nodal"};
  model->add_option("--method", mo->method,
                    "paper | modal | modal_pair | modal_residual | modal_stroke | measured (stack loads) | "
                    "modal_residual_nodal | measured_nodal (nodal loads); see docs/approximate-model.md")
      ->check(CLI::IsMember(methods));
  model->callback([mo] {
    if (mo->plate == "all") throw ConfigError("--plate all: `rtb model` builds one plate; name one (or use `rtb compare --plate all`)");
    const auto b = build(*mo);
    nlohmann::json j;
    const auto& Z = method_matrix(b.pm, mo->method);
    if (mo->method == "paper") j = reflector::model_json(b.pm.paper);
    else if (mo->method == "modal") j = reflector::model_json(b.pm.modal);
    else {
      const bool modal = mo->method.rfind("modal", 0) == 0;
      j = reflector::model_json(mo->plate, mo->method, modal ? b.pm.pair_factors.mode_numbers : std::vector<int>{}, {}, Z,
                                reflector::condition_number(Z));
    }
    if (mo->json) {
      std::cout << j.dump(1) << "\n";
      return;
    }
    std::cout << "plate " << mo->plate << ", method " << mo->method << "\nmodes used:";
    for (int m : j["modes_used"]) std::cout << " " << m;
    if (mo->method == "paper") std::cout << "\nfit " << reflector::fit_choice_name(b.pm.paper_options.fit);
    std::cout << "\nfit RMS (relative):";
    for (double e : j["fit_rms_rel"]) std::cout << " " << std::setprecision(3) << e;
    std::cout << "\nZ [um/N] (rows: output nodes, columns: actuators)\n";
    print_matrix(Z, 1e6);
    std::cout << "condition number " << j["condition_number"] << "\n";
  });

  auto* compare = root.add_subcommand("compare", "The paper's Table 2 procedure: models against the truth plant");
  auto co = std::make_shared<ModelOptions>();
  add_common(compare, *co);
  compare->callback([co] {
    if (co->plate == "all") {
      const auto paper = paper_options(*co);
      auto b = build_plant(*co, true);
      std::cerr << "rtb compare: every plate with actuators\n";
      const auto all = compare_all_plates(*b.plant, *b.solver, co->count, paper_modes(*co), paper);
      if (co->json) std::cout << all_plates_json(all).dump(1) << "\n";
      else std::cout << "# Approximate models against the truth plant, every plate\n\n" << all_plates_markdown_table(all);
      return;
    }
    auto b = build(*co);
    std::cerr << "rtb compare: forced cases on the truth plant (stack and nodal loads)\n";
    const auto c = compare_plate(b.pm, *b.solver, b.plant->model());
    if (co->json) std::cout << plate_comparison_json(c).dump(1) << "\n";
    else std::cout << plate_comparison_markdown(c);
  });
}

}  // namespace rtb::verify
