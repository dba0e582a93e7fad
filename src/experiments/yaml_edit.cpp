#include "experiments/yaml_edit.h"

#include <sstream>
#include <stdexcept>

namespace tiplab {

void SetYamlPath(YAML::Node root, const std::string& path, const YAML::Node& value, bool copy) {
  std::vector<std::string> keys;
  std::stringstream ss(path);
  std::string k;
  while (std::getline(ss, k, '.')) keys.push_back(k);
  if (keys.empty()) throw std::invalid_argument("empty path");
  YAML::Node node = root;
  std::string walked;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + keys[i];
    YAML::Node next;
    if (node.IsMap()) {
      bool found = false;
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.Scalar() == keys[i]) {
          next = it->second;
          found = true;
          break;
        }
      }
      if (!found) throw std::invalid_argument("'" + walked + "' does not exist");
    } else if (node.IsSequence()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(keys[i]);
      } catch (const std::exception&) {
        throw std::invalid_argument("'" + walked + "': expected a list index");
      }
      if (idx >= node.size()) throw std::invalid_argument("'" + walked + "' is past the list's end");
      next = node[idx];
    } else {
      throw std::invalid_argument("'" + walked + "' is inside a plain value");
    }
    if (i + 1 == keys.size()) {
      if (node.IsMap()) {
        node[keys[i]] = copy ? YAML::Clone(value) : value;
      } else {
        node[std::stoul(keys[i])] = copy ? YAML::Clone(value) : value;
      }
      return;
    }
    node.reset(next);
  }
}

std::string CanonicalYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << YAML::DoubleQuoted << node;
  return out.c_str();
}

}  // namespace tiplab
