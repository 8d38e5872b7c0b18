// Strict reader of the campaign description (see campaign_spec.h, docs/campaigns.md).
#include "verify/campaigns/campaign_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/json_reader.h"
#include "core/json_text.h"
#include "core/spec_json.h"
#include "thermal/season.h"
#include "verify/campaigns/counter_draws.h"

namespace rtb::verify {

namespace {

std::string read_text(const std::filesystem::path& file, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw ConfigError(what + " '" + file.string() + "' is not a readable file: give the path of a JSON file");
  }
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) throw ConfigError(what + " '" + file.string() + "' cannot be read (check its permissions)");
  return ss.str();
}

std::vector<double> read_hours(const JsonObject& axes) {
  const std::string path = axes.key_path("hours");
  if (!axes.has("hours")) return {12.0};
  const auto& raw = axes.raw("hours");
  std::vector<double> hours;
  if (raw.is_array()) {
    for (std::size_t i = 0; i < raw.size(); ++i) hours.push_back(json_number(raw[i], fmt::format("{}[{}]", path, i)));
  } else if (raw.is_object()) {
    const JsonObject range(raw, path);
    range.allow_only({"from", "to", "step"});
    const double from = range.number("from", 0.0), to = range.number("to", 23.0), step = range.positive("step");
    if (to < from) range.fail("to", fmt::format("{:.6g} is before from = {:.6g}", to, from));
    const long long n = std::llround(std::floor((to - from) / step + 1e-9)) + 1;
    if (n > 100000) range.fail("step", fmt::format("gives {} hours: at most 100000", n));
    for (long long k = 0; k < n; ++k) hours.push_back(from + double(k) * step);
  } else {
    throw ConfigError(path + ": expected an array of hours or {\"from\", \"to\", \"step\"}");
  }
  if (hours.empty()) throw ConfigError(path + ": no hour: give at least one local solar time in [0, 24)");
  std::set<double> seen;
  for (std::size_t i = 0; i < hours.size(); ++i) {
    if (!(hours[i] >= 0.0 && hours[i] < 24.0)) {
      throw ConfigError(fmt::format("{}[{}]: {:.6g} h is outside [0, 24): give a local solar time of the day", path, i,
                                    hours[i]));
    }
    if (!seen.insert(hours[i]).second) throw ConfigError(fmt::format("{}[{}]: hour {:.6g} repeated", path, i, hours[i]));
  }
  return hours;
}

std::vector<std::string> read_seasons(const JsonObject& axes) {
  if (!axes.has("seasons")) return {"equinox"};
  const std::string path = axes.key_path("seasons");
  const auto& raw = axes.raw("seasons");
  if (!raw.is_array() || raw.empty()) throw ConfigError(path + ": expected a non-empty array of season names");
  std::vector<std::string> seasons;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::string item = fmt::format("{}[{}]", path, i);
    if (!raw[i].is_string()) throw ConfigError(item + ": expected a season name (equinox, summer, autumn, winter, day:N)");
    const std::string s = raw[i].get<std::string>();
    try {
      thermal::parse_season(s);
    } catch (const ConfigError& e) {
      throw ConfigError(item + ": " + e.what());
    }
    if (!seen.insert(s).second) throw ConfigError(item + ": season " + s + " repeated");
    seasons.push_back(s);
  }
  return seasons;
}

std::vector<CampaignVariant> read_variants(const JsonObject& axes, const nlohmann::json& base) {
  std::vector<CampaignVariant> variants;
  std::set<std::string> names;
  for (const auto& v : axes.array_of_objects("variants")) {
    v.allow_only({"name", "overrides"});
    CampaignVariant cv;
    cv.name = v.string("name");
    if (cv.name.empty() || cv.name.find_first_of(",\"\n") != std::string::npos) {
      v.fail("name", "give a non-empty name without commas, quotes or line breaks (it is a CSV cell)");
    }
    if (!names.insert(cv.name).second) v.fail("name", "variant " + cv.name + " repeated");
    if (v.has("overrides")) {
      const auto& ov = v.raw("overrides");
      if (!ov.is_object()) v.fail("overrides", "expected an object of key path -> value");
      for (const auto& [key, value] : ov.items()) {
        const std::string item = v.key_path("overrides") + "." + key;
        nlohmann::json::json_pointer ptr;
        try {
          ptr = nlohmann::json::json_pointer(key);
        } catch (const nlohmann::json::exception&) {
          throw ConfigError(item + ": not a key path: write it as a JSON pointer, e.g. /plates/0/divisions");
        }
        if (ptr.empty() || !base.contains(ptr)) {
          throw ConfigError(item + ": the base description has no value at this key path (check the spelling and "
                                   "the array index; `rtb config --print-default` shows the keys)");
        }
        cv.overrides[key] = value;
      }
    }
    variants.push_back(std::move(cv));
  }
  if (variants.empty()) variants.push_back({"baseline", nlohmann::json::object()});
  return variants;
}

void read_monte_carlo(const JsonObject& root, const nlohmann::json& base, CampaignSpec& c) {
  if (!root.has("monte_carlo")) return;
  const auto mc = root.object("monte_carlo");
  mc.allow_only({"seed", "draws", "distributions"});
  if (mc.has("seed")) {
    c.seed = static_cast<unsigned long long>(json_integer(mc.raw("seed"), mc.key_path("seed"), 0, 9007199254740991LL));
  }
  c.draws = mc.integer("draws", 0, 0, 100000);
  for (const auto& d : mc.array_of_objects("distributions")) {
    d.allow_only({"path", "distribution", "sd", "half_width", "relative"});
    CampaignDistribution cd;
    cd.path = d.string("path");
    nlohmann::json::json_pointer ptr;
    try {
      ptr = nlohmann::json::json_pointer(cd.path);
    } catch (const nlohmann::json::exception&) {
      d.fail("path", "not a key path: write it as a JSON pointer, e.g. /beam_materials/m55j_box/cte_per_K");
    }
    if (ptr.empty() || !base.contains(ptr) || !base.at(ptr).is_number()) {
      d.fail("path", "the base description has no number at this key path");
    }
    const std::string kind = d.string("distribution", "normal");
    if (kind == "normal") {
      cd.kind = DrawKind::Normal;
      if (d.has("half_width")) d.fail("half_width", "a normal distribution takes sd");
      cd.spread = d.positive("sd");
    } else if (kind == "uniform") {
      cd.kind = DrawKind::Uniform;
      if (d.has("sd")) d.fail("sd", "a uniform distribution takes half_width");
      cd.spread = d.positive("half_width");
    } else {
      d.fail("distribution", "'" + kind + "' is not normal or uniform");
    }
    cd.relative = d.boolean("relative", false);
    // Each scattered value has its own generator stream (the hash of its key path, counter_draws.h).
    for (const auto& other : c.distributions) {
      if (other.path == cd.path) d.fail("path", cd.path + " repeated: scatter each value once");
      if (philox_stream_of(other.path) == philox_stream_of(cd.path)) {
        d.fail("path", cd.path + " and " + other.path + " share a generator stream (a one in 4e9 coincidence "
                                                         "of their hashes): vary one of them through variants instead");
      }
    }
    c.distributions.push_back(cd);
  }
  if (c.draws > 0 && c.distributions.empty()) {
    mc.fail("distributions", "draws > 0 needs at least one distribution");
  }
}

void read_analyses(const JsonObject& root, CampaignSpec& c, const nlohmann::json& base) {
  if (!root.has("analyses")) return;
  const auto an = root.object("analyses");
  an.allow_only({"thermal", "surface", "adjustment", "deployment"});
  if (an.has("deployment")) {
    const auto dep = an.object("deployment");
    dep.allow_only({"sweep_check"});
    if (!base.contains("deployment")) {
      an.fail("deployment", "the base description has no \"deployment\" section (hinges, latches): add one or "
                            "remove analyses.deployment");
    }
    c.deployment.enabled = true;
    c.deployment.sweep_check = dep.boolean("sweep_check", true);
  }
  if (an.has("thermal")) {
    const auto th = an.object("thermal");
    th.allow_only({"method"});
    const std::string m = th.string("method", "transient");
    if (m != "transient" && m != "steady") th.fail("method", "'" + m + "' is not transient or steady");
    c.thermal_steady = m == "steady";
  }
  if (an.has("surface")) {
    const auto s = an.object("surface");
    s.allow_only({"ruze_ghz"});
    c.ruze_frequency_hz = s.number("ruze_ghz", 60.0) * 1e9;
    if (!(c.ruze_frequency_hz > 0)) s.fail("ruze_ghz", "give a positive frequency [GHz]");
  }
  if (an.has("adjustment")) {
    const auto a = an.object("adjustment");
    a.allow_only({"plate", "controller", "model", "steps", "unlimited_stroke", "rho"});
    auto& adj = c.adjustment;
    adj.enabled = true;
    adj.plate = a.string("plate", adj.plate);
    bool found = adj.plate == "all";
    for (const auto& p : base.value("plates", nlohmann::json::array())) found = found || p.value("name", "") == adj.plate;
    if (!found) a.fail("plate", "the base description has no plate '" + adj.plate + "' (or use all)");
    adj.controller = a.string("controller", adj.controller);
    if (!std::set<std::string>{"lqr", "pi", "mpi", "lsq"}.count(adj.controller)) {
      a.fail("controller", "'" + adj.controller + "' is not lqr, pi, mpi or lsq");
    }
    // The text key converted here, once (verify/adjustment/model_key.h); the paper's printed Z (table1) is for
    // its 8-actuator plate only, not a campaign's model.
    const std::string model = a.string("model", std::string(model_key_name(adj.model)));
    const auto& keys = all_model_keys();
    const auto key = std::find_if(keys.begin(), keys.end(), [&](ModelKey k) { return model_key_name(k) == model; });
    if (key == keys.end() || *key == ModelKey::Table1) {
      a.fail("model", "'" + model + "' is not paper, modal, modal_pair, modal_residual or measured");
    }
    adj.model = *key;
    adj.steps = a.integer("steps", adj.steps, 1, 1000);
    adj.unlimited_stroke = a.boolean("unlimited_stroke", false);
    adj.rho = a.number("rho", adj.rho);
    if (!(adj.rho > 0)) a.fail("rho", "give a positive price of force");
  }
}

}  // namespace

CampaignSpec parse_campaign(const std::string& json_text, const std::string& origin,
                            const std::filesystem::path& base_dir) {
  const auto doc = parse_json_text(json_text, origin);
  try {
    const JsonObject root(doc, "");
    root.allow_only({"$comment", "name", "base", "axes", "monte_carlo", "analyses", "outputs"});
    CampaignSpec c;
    c.name = root.string("name");
    const std::string base = root.string("base", "default");
    if (base == "default") {
      c.base_json = default_antenna_json();
      c.base_origin = "the embedded default antenna";
    } else {
      const auto file = std::filesystem::path(base).is_absolute() ? std::filesystem::path(base) : base_dir / base;
      c.base_json = read_text(file, "base description");
      c.base_origin = file.string();
    }
    try {
      parse_structure_spec(c.base_json, c.base_origin);
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("base: ") + e.what());
    }
    const auto base_doc = parse_json_text(c.base_json, c.base_origin);
    if (root.has("axes")) {
      const auto axes = root.object("axes");
      axes.allow_only({"seasons", "hours", "variants"});
      c.seasons = read_seasons(axes);
      c.hours = read_hours(axes);
      c.variants = read_variants(axes, base_doc);
    } else {
      c.seasons = {"equinox"};
      c.hours = {12.0};
      c.variants = {{"baseline", nlohmann::json::object()}};
    }
    read_monte_carlo(root, base_doc, c);
    read_analyses(root, c, base_doc);
    if (root.has("outputs")) {
      const auto out = root.object("outputs");
      out.allow_only({"plots", "fast_path", "fast_path_tolerance"});
      c.plots = out.boolean("plots", true);
      c.fast_path = out.boolean("fast_path", true);
      c.fast_path_tolerance = out.number("fast_path_tolerance", c.fast_path_tolerance);
      if (!(c.fast_path_tolerance > 0 && c.fast_path_tolerance < 1)) {
        out.fail("fast_path_tolerance", "give a truncation threshold in (0, 1), e.g. 1e-4");
      }
    }
    return c;
  } catch (const ConfigError& e) {
    throw ConfigError(origin + ": " + e.what());
  }
}

CampaignSpec load_campaign(const std::filesystem::path& file) {
  const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  return parse_campaign(read_text(file, "campaign file"), file.string(), dir);
}

}  // namespace rtb::verify
