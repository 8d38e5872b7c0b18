// The main job (see main_job.h): the sections of report_sections.h in order, written into a staging folder that
// becomes the output folder at the end.
#include "verify/main_job.h"

#include <chrono>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/staged_folder.h"
#include "verify/report_format.h"
#include "verify/report_sections.h"

namespace rtb {

using report::fmt;

namespace {

// Every file the report lists must be in the folder before it is published.
void check_listed_files(const Report& rep) {
  if (!rep.json.contains("files")) return;
  for (const auto& f : rep.json["files"]) {
    const auto path = rep.dir / f["file"].get<std::string>();
    if (!std::filesystem::is_regular_file(path) || std::filesystem::file_size(path) == 0) {
      throw SolverError("rtb run: the report lists " + f["file"].get<std::string>() + " but it was not written");
    }
  }
}

void build_report(const StructureSpec& spec, const std::filesystem::path& dir, const MainJobOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Report rep;
  rep.dir = dir;
  rep.json["files"] = nlohmann::json::array();
  rep.md << "# RTB report: " << spec.name << "\n\n" << spec.description << "\n\n";
  rep.json["structure"] = spec.name;

  std::unique_ptr<render::SnapshotRenderer> renderer;
  if (options.images) renderer = std::make_unique<render::SnapshotRenderer>();

  Report::progress("building the truth plant");
  TruthPlant plant(build_structure_model(spec));
  rep.json["dof"] = plant.dof();
  Report::progress("factorising the tangent stiffness");
  StaticSolver solver(plant);
  ReportContext ctx{spec, plant, solver, renderer.get(), std::nullopt, std::nullopt, {}};

  structure_section(rep, ctx);
  if (!spec.plates.empty() && !plant.model().actuators.empty()) calibration_section(rep, ctx, options.compared_plate);
  if (options.validation) validation_section(rep);
  if (!spec.load_cases.empty()) static_section(rep, ctx);
  if (!spec.plates.empty()) {
    modes_section(rep, ctx);
    thermal_section(rep, ctx);
    plate_models_section(rep, ctx, options.compared_plate);
  }
  controllers_section(rep, ctx);
  // Shape adjustment (docs/adjustment.md) from the equinox thermal deformation, with every controller and model.
  if (!spec.plates.empty() && !plant.model().actuators.empty()) adjustment_section(rep, ctx);
  pattern_section(rep, ctx);  // the far-field pattern before and after adjustment (docs/pattern.md)
  if (spec.deployment) deployment_section(rep, ctx);

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.json["wall_s"] = wall;
  rep.md << "---\nWritten by `rtb run` in " << fmt(wall) << " s.\n";
  check_listed_files(rep);
  write_file_atomic(dir / "report.json", rep.json.dump(1) + "\n");
  write_file_atomic(dir / "report.md", rep.md.str());
}

}  // namespace

void run_main_job(const StructureSpec& spec, const std::filesystem::path& out_dir, const MainJobOptions& options) {
  build_folder_atomically(out_dir, "report.json", [&](const std::filesystem::path& staging) {
    Report::progress("writing into " + staging.string());
    build_report(spec, staging, options);
  });
  Report::progress("wrote " + (out_dir / "report.md").string());
}

}  // namespace rtb
