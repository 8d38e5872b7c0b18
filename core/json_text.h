// Parsing JSON text into a document, with errors a user can act on: a syntax error or a number that does
// not fit in a double (1e400) is a ConfigError naming the origin (file), the line and column, and the key path
// of the value being read ("plate_materials.al.layer.E_Pa"); so is a key written twice in one object (the
// document would keep only one of its values), naming its path.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace rtb {

// Parses `text`; `origin` names it in messages (a file name). Throws ConfigError on any failure.
nlohmann::json parse_json_text(const std::string& text, const std::string& origin);

}  // namespace rtb
