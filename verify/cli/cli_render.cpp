// `rtb render`: one snapshot of the truth plant to a PNG (verify/report/plant_snapshot.h): the structure, a natural
// mode, a load case of the description or an orbital thermal case; one plate or the whole antenna; a camera
// preset, deformation scale and colour range in micrometres.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/error.h"

#include "core/number_format.h"
#include "core/spec_json.h"
#include "render/snapshot_renderer.h"
#include "verify/cli/cli_commands.h"
#include "verify/cli/cli_options.h"
#include "verify/report/plant_snapshot.h"

namespace rtb::verify {

void add_render_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("render", "One snapshot of the truth plant (structure, mode, load case, thermal) as PNG");
  struct Options {
    std::string config, what = "structure", load_case, season = "equinox", camera = "isometric", range = "symmetric",
                        out;
    std::vector<std::string> plates;
    int mode = 1;
    double hour = kEquinoxHour, scale = -1;
    int width = 1200, height = 900;
  };
  auto opt = std::make_shared<Options>();
  add_config_option(cmd, opt->config);
  cmd->add_option("--what", opt->what, "structure | mode | load-case | thermal (default structure)");
  cmd->add_option("--mode", opt->mode, "Mode number for --what mode, from 1 as `rtb modes` lists them (default 1)");
  cmd->add_option("--load-case", opt->load_case, "Load case of the description for --what load-case");
  cmd->add_option("--season", opt->season, "For --what thermal: equinox (vernal), summer, winter, autumn or day:N");
  cmd->add_option("--hour", opt->hour, "For --what thermal: local solar time [h] in [0, 24) (default 12)");
  cmd->add_option("--plate", opt->plates, "Show only this plate (repeatable); default: the whole antenna");
  cmd->add_option("--camera", opt->camera, "isometric | top | front | side (default isometric)");
  auto* scale = cmd->add_option("--scale", opt->scale, "Deformation scale factor (default: automatic, written on the image)");
  cmd->add_option("--range", opt->range, "Colour range: auto | symmetric (default) | MIN,MAX in micrometres");
  cmd->add_option("--size", [opt](const CLI::results_t& r) {
    if (r.size() != 1 || std::sscanf(r[0].c_str(), "%dx%d", &opt->width, &opt->height) != 2 || opt->width < 64 ||
        opt->height < 64 || opt->width > 8000 || opt->height > 8000) {
      throw ConfigError("--size " + (r.empty() ? std::string() : r[0]) + ": expected WxH in pixels, 64 to 8000 each");
    }
    return true;
  }, "Image size WxH in pixels (default 1200x900)");
  cmd->add_option("--out", opt->out, "Output PNG file")->required();
  cmd->callback([opt, scale] {
    // Check every option before the (slow) plant is built.
    PlantSnapshotRequest q;
    q.what = snapshot_subject_from_name(opt->what);
    q.mode = opt->mode;
    if (q.what == SnapshotSubject::Mode && (q.mode < 1 || q.mode > 400)) {
      throw ConfigError("--mode " + std::to_string(q.mode) + ": modes are numbered from 1 to at most 400");
    }
    if (q.what == SnapshotSubject::LoadCase && opt->load_case.empty()) {
      throw ConfigError("--what load-case needs --load-case NAME");
    }
    q.load_case = opt->load_case;
    try {
      q.season = thermal::parse_season(opt->season);
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("--season: ") + e.what());
    }
    try {
      thermal::check_hour(opt->hour);
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("--hour: ") + e.what());
    }
    q.hour = opt->hour;
    try {
      q.camera = render::camera_preset_from_name(opt->camera);
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("--camera: ") + e.what());
    }
    if (scale->count() > 0 && !(std::isfinite(opt->scale) && opt->scale >= 0)) {
      throw ConfigError("--scale " + format_number(opt->scale, 6) + ": the deformation scale must be a finite number >= 0");
    }
    q.scale = scale->count() > 0 ? opt->scale : -1.0;
    parse_snapshot_range(opt->range, q);
    q.width = opt->width;
    q.height = opt->height;
    const std::filesystem::path out(opt->out);
    if (out.extension() != ".png") throw ConfigError("--out " + opt->out + ": the file name must end in .png");
    const auto folder = out.parent_path().empty() ? std::filesystem::path(".") : out.parent_path();
    if (!std::filesystem::is_directory(folder)) {
      throw ConfigError("--out " + opt->out + ": the folder " + folder.string() + " does not exist");
    }
    const auto spec = load_spec_or_default(opt->config);
    bodies::TruthPlant plant(bodies::build_structure_model(spec));
    q.plates = plate_indices(plant.model(), opt->plates);
    std::cerr << "rtb render: " << plant.dof() << " degrees of freedom, solving " << opt->what << "...\n";
    const auto snap = plant_snapshot(plant, q);
    render::SnapshotRenderer renderer;
    renderer.render_to_png(snap.scene, snap.options, out);
    std::cerr << "rtb render: wrote " << out.string() << " (deformation scale " << snap.options.deformation_scale
              << ")\n";
  });
}

}  // namespace rtb::verify
