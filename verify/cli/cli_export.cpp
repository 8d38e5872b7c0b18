// `rtb export --format calculix FILE.inp`: the truth plant's structure model as a CalculiX input deck
// (bodies/calculix_deck.h; docs/export.md), written atomically.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "bodies/calculix_deck.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/spec_json.h"
#include "verify/cli/cli_commands.h"

namespace rtb::verify {

namespace {

// The command's options; the deck's own defaults (bodies/calculix_deck.h) are the options' defaults.
struct ExportOptions {
  std::string config, format, file;
  int frequencies = bodies::CalculixDeckOptions{}.frequency_count;
  double soak = bodies::CalculixDeckOptions{}.soak_K;
  bool json = false;
};

}  // namespace

void add_export_command(CLI::App& root) {
  auto opt = std::make_shared<ExportOptions>();
  auto* cmd = root.add_subcommand("export", "Write the truth plant as an input deck of another finite-element code");
  cmd->add_option("--config", opt->config, "Structure description (JSON); default: the embedded 5 m antenna");
  cmd->add_option("--format", opt->format, "Deck format: calculix (Abaqus-style .inp for ccx)")->required();
  cmd->add_option("--frequencies", opt->frequencies, "Modes of the frequency step")->capture_default_str();
  cmd->add_option("--soak", opt->soak, "Uniform temperature rise of the soak step [K]; 0: no soak step")->capture_default_str();
  cmd->add_flag("--json", opt->json, "Print a JSON summary instead of text");
  cmd->add_option("FILE", opt->file, "Output deck (FILE.inp)")->required();
  cmd->callback([opt] {
    if (opt->format != "calculix") {
      throw ConfigError("--format " + opt->format + ": unknown deck format; the one format is calculix");
    }
    bodies::CalculixDeckOptions o;
    o.frequency_count = opt->frequencies;
    o.soak_K = opt->soak;
    if (o.frequency_count < 1) throw ConfigError(fmt::format("--frequencies {}: give 1 or more modes", o.frequency_count));
    const auto deck = bodies::calculix_deck(bodies::build_structure_model(load_spec_or_default(opt->config)), o);
    write_file_atomic(opt->file, deck.text);
    if (opt->json) {
      const nlohmann::json j = {{"file", opt->file},           {"format", "calculix"},
                                {"nodes", deck.nodes},         {"elements", deck.elements},
                                {"split_elements", deck.split_elements}, {"frequencies", o.frequency_count},
                                {"static_steps", deck.static_steps},     {"skipped_load_cases", deck.skipped_cases},
                                {"output_nodes", deck.output_nodes.size()}};
      std::cout << j.dump(1) << "\n";
      return;
    }
    std::cout << "wrote " << opt->file << ": " << deck.nodes << " nodes, " << deck.elements << " elements ("
              << deck.split_elements << " sliver quadrilaterals as two triangles), a frequency step ("
              << o.frequency_count << " modes) and " << deck.static_steps.size() << " static steps\n";
    for (const auto& s : deck.skipped_cases) std::cout << "  skipped load case " << s << "\n";
  });
}

}  // namespace rtb::verify
