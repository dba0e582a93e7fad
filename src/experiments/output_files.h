// Files of a results folder: atomic writes, content hashes, provenance.
#pragma once

#include <string>

#include "common/files.h"
#include "experiments/experiment.h"

namespace tiplab {

// The folder a command writes into is its own or refused (ClaimFolder), and every file in it
// is written atomically with checked writes (common/files.h).
// FNV-1a 64-bit hash of a text, 16 hex digits (stable across platforms and runs).
std::string HashText(const std::string& text);
// The text of experiment.json (name, hash, case count): the marker of a run's folder.
std::string ExperimentJson(const ExperimentSpec& e);
// experiment.resolved.txt (the canonical text), the
// model files used, and provenance.json (git revision, library versions, seeds).
void WriteProvenance(const ExperimentSpec& e, const std::string& out_dir);

// Makes `dir` the folder of one run of a command, identified by `marker` (a file name in it,
// such as experiment.json) holding JSON with a "hash" key. `marker_text` is written (created
// atomically, once) if the folder is new or empty. Throws InputError if the folder holds
// another hash's marker, or files but no marker (a folder this command did not make), or is
// not a folder. Returns true if this call created the marker. `command` names the command in
// messages ("run", "simulate").
bool ClaimFolder(const std::string& dir, const std::string& marker, const std::string& hash,
                 const std::string& marker_text, const std::string& command);

}  // namespace tiplab
