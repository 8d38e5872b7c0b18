// Mode selection of the paper's Section 2.2 (see mode_selection.h).
#include "reflector/mode_selection.h"

#include <algorithm>
#include <charconv>
#include <numeric>
#include <set>

#include "core/error.h"

namespace rtb::reflector {

namespace {

std::string plate_label(const PlateModeSet& m) { return m.plate.empty() ? std::string("(unnamed plate)") : m.plate; }

ModeSelection selection_from_columns(const PlateModeSet& modes, std::vector<int> columns) {
  std::sort(columns.begin(), columns.end(), [&](int a, int b) {
    return modes.mode_numbers[static_cast<size_t>(a)] < modes.mode_numbers[static_cast<size_t>(b)];
  });
  ModeSelection s;
  s.columns = columns;
  for (int c : columns) s.mode_numbers.push_back(modes.mode_numbers[static_cast<size_t>(c)]);
  return s;
}

}  // namespace

void validate_mode_set(const PlateModeSet& m) {
  const std::string p = "mode set of plate " + plate_label(m) + ": ";
  const auto n_nodes = m.nodes.rows();
  const auto n_modes = m.shapes.cols();
  if (n_nodes == 0) throw ConfigError(p + "no nodes; export the plate's node coordinates");
  if (n_modes == 0) throw ConfigError(p + "no modes; export at least one mode shape");
  if (m.shapes.rows() != n_nodes)
    throw ConfigError(p + "shapes has " + std::to_string(m.shapes.rows()) + " rows but there are " +
                      std::to_string(n_nodes) + " nodes; give one row per node");
  if (m.frequencies_hz.size() != n_modes || m.eigenvalues.size() != n_modes ||
      static_cast<Eigen::Index>(m.mode_numbers.size()) != n_modes ||
      static_cast<Eigen::Index>(m.classes.size()) != n_modes)
    throw ConfigError(p + "frequencies_hz, eigenvalues, mode_numbers and classes must each have one entry per "
                      "shape column (" + std::to_string(n_modes) + ")");
  if (!m.nodes.allFinite()) throw ConfigError(p + "a node coordinate is not finite");
  if (!m.shapes.allFinite()) throw ConfigError(p + "a mode shape value is not finite");
  if (!m.eigenvalues.allFinite() || !m.frequencies_hz.allFinite())
    throw ConfigError(p + "an eigenvalue or frequency is not finite");
  std::set<int> seen;
  for (int n : m.mode_numbers) {
    if (n < 1) throw ConfigError(p + "mode number " + std::to_string(n) + " is not 1-based positive");
    if (!seen.insert(n).second) throw ConfigError(p + "mode number " + std::to_string(n) + " appears twice");
  }
}

bool is_paper_mode_class(ModeClass c) {
  return c == ModeClass::Bending || c == ModeClass::Torsion || c == ModeClass::BendingTorsion;
}

ModeSelection select_paper_modes(const PlateModeSet& modes) {
  validate_mode_set(modes);
  std::vector<int> cols;
  for (size_t c = 0; c < modes.classes.size(); ++c)
    if (is_paper_mode_class(modes.classes[c])) cols.push_back(static_cast<int>(c));
  if (cols.empty())
    throw ModelError("plate " + plate_label(modes) + ": none of its " + std::to_string(modes.classes.size()) +
                     " modes is classed bending or torsion; export more modes or list the modes explicitly");
  return selection_from_columns(modes, cols);
}

ModeSelection select_paper_procedure_modes(const PlateModeSet& modes, int count) {
  if (count < 1) throw ConfigError("plate " + plate_label(modes) + ": the paper's procedure needs at least one mode");
  ModeSelection s = select_paper_modes(modes);
  if (static_cast<int>(s.columns.size()) < count)
    throw ModelError("plate " + plate_label(modes) + ": only " + std::to_string(s.columns.size()) + " of the " +
                     std::to_string(modes.classes.size()) + " exported modes are classed bending or torsion, the paper's "
                     "procedure keeps " + std::to_string(count) + "; export more modes (--count)");
  s.columns.resize(static_cast<size_t>(count));
  s.mode_numbers.resize(static_cast<size_t>(count));
  return s;
}

ModeSelection select_listed_modes(const PlateModeSet& modes, const std::vector<int>& numbers) {
  validate_mode_set(modes);
  if (numbers.empty()) throw ConfigError("plate " + plate_label(modes) + ": the mode list is empty; give e.g. 1,2,5");
  ModeSelection s;
  std::set<int> seen;
  for (int n : numbers) {
    if (!seen.insert(n).second)
      throw ConfigError("plate " + plate_label(modes) + ": mode " + std::to_string(n) + " is listed twice");
    const auto it = std::find(modes.mode_numbers.begin(), modes.mode_numbers.end(), n);
    if (it == modes.mode_numbers.end()) {
      const auto [lo, hi] = std::minmax_element(modes.mode_numbers.begin(), modes.mode_numbers.end());
      throw ConfigError("plate " + plate_label(modes) + ": mode " + std::to_string(n) +
                        " does not exist in the exported set (mode numbers " + std::to_string(*lo) + ".." +
                        std::to_string(*hi) + "); list existing modes or export more");
    }
    s.columns.push_back(static_cast<int>(it - modes.mode_numbers.begin()));
    s.mode_numbers.push_back(n);
  }
  return s;
}

ModeSelection select_all_modes(const PlateModeSet& modes) {
  validate_mode_set(modes);
  std::vector<int> cols(modes.mode_numbers.size());
  std::iota(cols.begin(), cols.end(), 0);
  return selection_from_columns(modes, cols);
}

std::vector<int> parse_mode_list(std::string_view text) {
  std::vector<int> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view item = text.substr(start, end - start);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    int value = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || value < 1)
      throw ConfigError("mode list \"" + std::string(text) + "\": item \"" + std::string(item) +
                        "\" is not a positive mode number; write e.g. 1,2,5,6");
    out.push_back(value);
    start = end + 1;
  }
  return out;
}

}  // namespace rtb::reflector
