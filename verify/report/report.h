// The main job's report: Markdown text, a JSON object holding every figure in it, and the files (CSV, PNG,
// GIF, VTU) written beside it in the output folder. Every file is written atomically (core/atomic_file.h).
#pragma once
#include <nlohmann/json.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

namespace rtb::verify {

struct Report {
  std::filesystem::path dir;   // the folder being written (the staging folder of the main job; exists)
  nlohmann::json json = nlohmann::json::object();
  std::ostringstream md;

  // Records an image or other output file written into `dir`: listed in json["files"] with its caption; images
  // (png, gif) are also shown in the Markdown.
  void file(const std::string& name, const std::string& caption) {
    json["files"].push_back({{"file", name}, {"caption", caption}});
    const auto ext = std::filesystem::path(name).extension();
    if (ext == ".png" || ext == ".gif") md << "![" << caption << "](" << name << ")\n\n";
  }

  // Progress line on stderr.
  static void progress(const std::string& what) { std::cerr << "rtb run: " << what << "\n"; }
};

}  // namespace rtb::verify
