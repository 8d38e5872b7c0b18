// Which Z a shape controller is designed on (docs/adjustment.md): the paper's approximate model (Eq. 14), the
// modal truncations beside it, the truth plant's measured influence, or the paper's printed Table 1. One enum
// for the code, one text key per value at the boundary (command line, campaign files, report.json).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace rtb::verify {

enum class ModelKey { Paper, Modal, ModalPair, ModalResidual, Measured, Table1 };

// Every key, in the order the documentation and the error messages list them.
const std::vector<ModelKey>& all_model_keys();

// "paper", "modal", "modal_pair", "modal_residual", "measured", "table1".
std::string_view model_key_name(ModelKey key);

// The key of `text`; ConfigError naming the accepted keys otherwise.
ModelKey parse_model_key(const std::string& text);

// The text keys of all_model_keys() (for a CLI11 IsMember check).
std::vector<std::string> model_key_names();

}  // namespace rtb::verify
