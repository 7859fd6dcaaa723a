#include "core/io/files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/io/errors.hpp"

namespace aeos {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading (" + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read failed");
  return ss.str();
}

namespace {
// The temporary sibling both writers use, opened for writing; "cannot write" names path otherwise.
std::FILE* open_temp_beside(const std::string& path, std::string* tmp) {
  *tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp->c_str(), "wb");
  if (!f) throw OutputError(path + ": cannot write (" + std::strerror(errno) + ")");
  return f;
}
}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  std::string tmp;
  std::FILE* f = open_temp_beside(path, &tmp);
  const bool wrote = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int saved_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !flushed || !closed) {
    std::remove(tmp.c_str());
    throw OutputError(path + ": write failed (" + std::strerror(saved_errno) + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot replace (" + std::strerror(e) + ")");
  }
}

void check_writable(const std::string& path) {
  std::string tmp;
  std::fclose(open_temp_beside(path, &tmp));
  std::remove(tmp.c_str());
}

}  // namespace aeos
