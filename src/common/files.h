// Writing files so that nothing is lost silently: every write and the close are checked (a full
// disk or a file-size limit is an error naming the file), and whole files appear atomically.
#pragma once

#include <cstdio>
#include <string>

namespace tiplab {

// A file written as a stream (truth.csv while a simulation runs). Throws std::runtime_error
// naming the file and the system's reason on the first failed write or close.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);  // truncates
  ~OutputFile();                                 // closes without checking: call close()
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const std::string& text);
  void close();  // flushes and closes; throws if anything written did not reach the file
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

// Writes `text` to a temporary file beside `path` (unique to this process and call, so that
// two writers never share one), then renames it over `path`: a reader sees the old file or the
// new one, never half of one. A failed write removes the temporary and throws.
void WriteFileAtomically(const std::string& path, const std::string& text);

// As WriteFileAtomically, but only if `path` does not exist yet (atomically: of two processes
// racing, one creates it). Returns false, writing nothing, if it existed.
bool CreateFileAtomically(const std::string& path, const std::string& text);

// The whole content of a file; throws std::runtime_error naming it if it cannot be read.
std::string ReadWholeFile(const std::string& path);

}  // namespace tiplab
