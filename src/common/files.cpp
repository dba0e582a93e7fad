#include "common/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tiplab {
namespace {

[[noreturn]] void Fail(const std::string& what, const std::string& path, int err) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(err));
}

// A temporary name in the same folder (so that rename is atomic), unique per process and call.
std::string TempNameFor(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + name + "." + std::to_string(getpid()) + "." + std::to_string(++counter) +
         ".tmp";
}

// Writes all of `text` to a new file at `tmp`; removes it and throws on any failure.
void WriteNew(const std::string& tmp, const std::string& text) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) Fail("cannot create", tmp, errno);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      ::unlink(tmp.c_str());
      Fail("cannot write", tmp, err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    Fail("cannot write", tmp, err);
  }
}

}  // namespace

OutputFile::OutputFile(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) Fail("cannot create", path, errno);
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
}

void OutputFile::write(const std::string& text) {
  if (!file_) throw std::runtime_error("write after close of " + path_);
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    const int err = errno;
    std::fclose(file_);
    file_ = nullptr;
    Fail("cannot write", path_, err);
  }
}

void OutputFile::close() {
  if (!file_) return;
  const bool flushed = std::fflush(file_) == 0;
  const int flush_err = errno;
  const bool closed = std::fclose(file_) == 0;
  const int close_err = errno;
  file_ = nullptr;
  if (!flushed) Fail("cannot write", path_, flush_err);
  if (!closed) Fail("cannot close", path_, close_err);
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = TempNameFor(path);
  WriteNew(tmp, text);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    Fail("cannot rename a temporary over", path, err);
  }
}

bool CreateFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = TempNameFor(path);
  WriteNew(tmp, text);
  // link() fails with EEXIST instead of replacing: of two racing creators, one wins.
  const int rc = ::link(tmp.c_str(), path.c_str());
  const int err = errno;
  ::unlink(tmp.c_str());
  if (rc == 0) return true;
  if (err == EEXIST) return false;
  if (err != EPERM && err != EOPNOTSUPP && err != ENOSYS) Fail("cannot create", path, err);
  // A file system without hard links: exclusive creation still, written in place.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    Fail("cannot create", path, errno);
  }
  ::close(fd);
  WriteFileAtomically(path, text);
  return true;
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail("cannot open", path, errno);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) Fail("cannot read", path, errno);
  return text.str();
}

}  // namespace tiplab
