// Files of a results folder: atomic writes, content hashes, provenance.
#pragma once

#include <string>

#include "experiments/experiment.h"

namespace tiplab {

// Writes `text` to path.tmp, then renames it over `path`: a reader never sees half a file, and
// a killed run leaves either the old file or the new one.
void WriteFileAtomically(const std::string& path, const std::string& text);
// FNV-1a 64-bit hash of a text, 16 hex digits (stable across platforms and runs).
std::string HashText(const std::string& text);
// experiment.json (name, hash, case count), experiment.resolved.txt (the canonical text), the
// model files used, and provenance.json (git revision, library versions, seeds).
void WriteProvenance(const ExperimentSpec& e, const std::string& out_dir);

}  // namespace tiplab
