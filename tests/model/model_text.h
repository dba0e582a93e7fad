// Line-level editing of model-file text for the loader and fuzz tests: read a bundled model,
// find the line of a key by walking its indented path, and edit one line in memory.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tiplab::testing {

inline std::string ModelPath(const std::string& file) {
  return std::string(TIPLAB_SOURCE_DIR) + "/models/" + file;
}

inline std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Lines without their '\n'; a final newline does not make an extra empty line.
inline std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string::size_type start = 0;
  while (start < text.size()) {
    const auto end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

inline std::string JoinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// 1-based number of the line that starts with prefixes.back(), found by looking for each prefix
// in turn below the previous one (so {"bodies:", "  boom:", "    mass:"} finds bodies.boom.mass
// and not cylinders.boom). Throws if a prefix is not found: the test then fails loudly.
inline int FindLine(const std::string& text, const std::vector<std::string>& prefixes) {
  const std::vector<std::string> lines = SplitLines(text);
  std::size_t from = 0;
  int found = 0;
  for (const auto& p : prefixes) {
    found = 0;
    for (std::size_t i = from; i < lines.size(); ++i) {
      if (lines[i].rfind(p, 0) == 0) {
        found = static_cast<int>(i) + 1;
        from = i + 1;
        break;
      }
    }
    if (found == 0) throw std::runtime_error("FindLine: no line starting with '" + p + "'");
  }
  return found;
}

inline std::string LineAt(const std::string& text, int line) {
  return SplitLines(text).at(static_cast<std::size_t>(line - 1));
}

inline std::string ReplaceLine(const std::string& text, int line, const std::string& with) {
  std::vector<std::string> lines = SplitLines(text);
  lines.at(static_cast<std::size_t>(line - 1)) = with;
  return JoinLines(lines);
}

// Replaces the one occurrence of `from` in the given line; throws if it is not there.
inline std::string ReplaceInLine(const std::string& text, int line, const std::string& from,
                                 const std::string& to) {
  std::string l = LineAt(text, line);
  const auto pos = l.find(from);
  if (pos == std::string::npos) {
    throw std::runtime_error("ReplaceInLine: '" + from + "' not in line " + std::to_string(line));
  }
  l.replace(pos, from.size(), to);
  return ReplaceLine(text, line, l);
}

inline std::string DeleteLine(const std::string& text, int line) {
  std::vector<std::string> lines = SplitLines(text);
  lines.erase(lines.begin() + (line - 1));
  return JoinLines(lines);
}

// Inserts `what` as a new line after line `after` (so it becomes line after + 1).
inline std::string InsertLineAfter(const std::string& text, int after, const std::string& what) {
  std::vector<std::string> lines = SplitLines(text);
  lines.insert(lines.begin() + after, what);
  return JoinLines(lines);
}

}  // namespace tiplab::testing
