// dem.device's contact_model: its words, its doc and what the chosen model asks of the inputs,
// all from the engine's one list of normal models (engine/contact_models.hpp), so that a model
// added to the engine is a choice here without an edit.
#include <string>
#include <vector>

#include "plugin/parse.hpp"

namespace maic::dem_plugin {

std::vector<std::string> contact_model_words() {
  std::vector<std::string> out;
  for (const dem::NormalModelInfo& m : dem::normal_models()) out.emplace_back(m.name);
  return out;
}

std::vector<std::string> contact_model_words(bool stiffness) {
  std::vector<std::string> out;
  for (const dem::NormalModelInfo& m : dem::normal_models())
    if (m.takes_stiffness == stiffness) out.emplace_back(m.name);
  return out;
}

std::string contact_model_doc() {
  const auto models = dem::normal_models();
  std::string doc = "Normal contact: ";
  for (std::size_t k = 0; k < models.size(); ++k) {
    if (k > 0) doc += k + 1 == models.size() ? " or " : ", ";
    doc += models[k].doc;
  }
  return doc;
}

const dem::NormalModelInfo& contact_model(const Params& p) {
  return dem::normal_model_info(dem::normal_model_named(p.string("contact_model")));
}

bool takes_stiffness(const Params& p) {
  return contact_model(p).takes_stiffness;
}

}  // namespace maic::dem_plugin
