// The work of `rtb config` (see config_command.h).
#include "verify/commands/config_command.h"

#include "bodies/free_motion_check.h"
#include "bodies/mesh_quality.h"
#include "bodies/structure_checks.h"
#include "bodies/structure_model.h"
#include "core/description_error.h"
#include "core/error.h"
#include "core/spec_json.h"

namespace rtb::verify {

ConfigCommandResult run_config_command(const ConfigCommandOptions& o) {
  ConfigCommandResult r;
  r.print_default = o.print_default;
  if (o.print_default) return r;
  r.spec = load_spec_or_default(o.check);
  // `rtb static` solves the description's load cases: without one it has nothing to solve (exit 2), so the check
  // that promises `static` would run refuses it too.
  if (r.spec.load_cases.empty()) {
    throw DescriptionConfigError("load_cases: the description has no load case, so `rtb static` has nothing to "
                                 "solve; add one (docs/configuration.md, load_cases)");
  }
  // The validation pass every command runs (bodies/structure_checks.h), on the structure model: plain data,
  // built without the Simbody plant. The model's errors name the file (core/description_error.h); a free
  // rigid-body motion is exit 3, as in `rtb static`.
  const auto model = bodies::build_structure_model(r.spec);
  in_description([&model] { bodies::check_no_free_motion(model); });
  r.nodes = model.nodes.size();
  r.mesh_quality = bodies::mesh_quality_text(bodies::mesh_quality(model.plate_meshes));
  r.estimated_dof = bodies::estimated_dof(r.spec);
  return r;
}

void print_config_command(std::ostream& os, const ConfigCommandResult& r) {
  if (r.print_default) {
    os << default_antenna_json();
    return;
  }
  const auto& spec = r.spec;
  os << "name: " << spec.name << "\n"
     << "plates: " << spec.plates.size() << ", truss nodes: " << spec.truss_nodes.size()
     << ", truss members: " << spec.truss_members.size() << ", beams: " << spec.beams.size()
     << ", actuators: " << spec.actuators.size() << ", supports: " << spec.supports.size()
     << ", load cases: " << spec.load_cases.size() << "\n"
     << "nodes: " << r.nodes << ", degrees of freedom before supports: " << r.estimated_dof << " (limit max_dof "
     << spec.max_dof << ")\n"
     << "description is valid\n"
     << r.mesh_quality;
}

}  // namespace rtb::verify
