// Strict loading of excavator model files (models/*.yaml; format in docs/model.md).
#pragma once

#include <string>

#include "common/yaml_reader.h"
#include "model/excavator_model.h"

namespace tiplab {

// Loads and validates a model file. Throws InputError ("file:line:col: key: message") on any
// unknown, missing, duplicate, mistyped or non-finite value and on any physically impossible
// model (see ValidateModel).
ExcavatorModel LoadModel(const std::string& path);
// The same for text in memory; `name` stands for the file name in messages.
ExcavatorModel ParseModel(const std::string& text, const std::string& name);
// The same for a parsed document (its nodes' lines and columns name the places in messages).
ExcavatorModel ReadModelNode(const YamlValue& root);

}  // namespace tiplab
