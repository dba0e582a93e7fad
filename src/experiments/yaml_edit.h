// Edits of parsed YAML for sweeps: deep copies and replacing the value at a dotted key path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace tiplab {

// Replaces the value at `path` ("a.b.c"; list elements as "a.2.c") inside `root` (edited in
// place; `root` should be a deep copy). Throws std::invalid_argument naming the first key of the
// path that does not exist: a sweep may only change values that the file already has.
// With copy = false the value node itself is put in (its line and column kept; it must not be
// shared with another thread's tree).
void SetYamlPath(YAML::Node root, const std::string& path, const YAML::Node& value,
                 bool copy = true);

// A canonical one-line text of a node (flow style, keys in file order): equal texts mean equal
// inputs, so it keys the cache of simulated ground truths.
std::string CanonicalYaml(const YAML::Node& node);

}  // namespace tiplab
