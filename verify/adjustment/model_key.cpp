// The model keys of verify/adjustment/model_key.h and their text form.
#include "verify/adjustment/model_key.h"

#include "core/error.h"

namespace rtb::verify {

const std::vector<ModelKey>& all_model_keys() {
  static const std::vector<ModelKey> keys = {ModelKey::Paper,         ModelKey::Modal,    ModelKey::ModalPair,
                                             ModelKey::ModalResidual, ModelKey::Measured, ModelKey::Table1};
  return keys;
}

std::string_view model_key_name(ModelKey key) {
  switch (key) {
    case ModelKey::Paper: return "paper";
    case ModelKey::Modal: return "modal";
    case ModelKey::ModalPair: return "modal_pair";
    case ModelKey::ModalResidual: return "modal_residual";
    case ModelKey::Measured: return "measured";
    case ModelKey::Table1: return "table1";
  }
  throw InternalError("model_key_name: a ModelKey outside the enum");
}

std::vector<std::string> model_key_names() {
  std::vector<std::string> names;
  for (ModelKey k : all_model_keys()) names.emplace_back(model_key_name(k));
  return names;
}

ModelKey parse_model_key(const std::string& text) {
  for (ModelKey k : all_model_keys()) {
    if (model_key_name(k) == text) return k;
  }
  throw ConfigError("model '" + text + "' is not known (use paper, modal, modal_pair, modal_residual, measured or table1)");
}

}  // namespace rtb::verify
