// Options that several `rtb` subcommands share, registered with one wording and one meaning everywhere:
// --config (the structure description, default the embedded antenna) and --json (one JSON object on stdout).
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace rtb::verify {

// --config FILE into `path`; empty means the embedded default antenna (load_spec_or_default).
CLI::Option* add_config_option(CLI::App* cmd, std::string& path);

// --json into `json`; `what` says what the JSON object holds when it is more than the text output.
CLI::Option* add_json_flag(CLI::App* cmd, bool& json, const std::string& what = "Print one JSON object instead of text");

}  // namespace rtb::verify
