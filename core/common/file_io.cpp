#include "common/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "common/error.hpp"

namespace gw {

namespace {

// Writes all of `content` to fd (retrying short writes and EINTR); false on error (errno set).
bool writeAll(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string errnoText() { return std::strerror(errno); }

}  // namespace

void writeFileAtomic(const std::string& path, const std::string& content, int mode) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::random_device rd;
  const fs::path tmp = dir / (target.filename().string() + ".tmp" + std::to_string(rd()));
  // A replaced file keeps its permissions; a new one gets 0666 & ~umask (as std::ofstream would).
  struct stat st {};
  const mode_t keep = ::stat(path.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0666;
  const mode_t new_mode = mode >= 0 ? static_cast<mode_t>(mode) : keep;
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, new_mode);
  if (fd < 0) throw InputError(path, "cannot open for writing: " + errnoText());
  auto fail = [&](const std::string& what) {
    const std::string why = what + ": " + errnoText();
    ::close(fd);
    ::unlink(tmp.c_str());
    throw InputError(path, why);
  };
  if (mode >= 0 && ::fchmod(fd, new_mode) != 0) fail("cannot set its permissions");  // umask aside
  if (!writeAll(fd, content)) fail("write failed (disk full?)");
  // The data reaches the disk before the rename makes it visible: a power cut
  // leaves the complete old file or the complete new one, never an empty one.
  if (::fsync(fd) != 0) fail("cannot flush to disk");
  if (::close(fd) != 0) {
    const std::string why = "write failed on close: " + errnoText();
    ::unlink(tmp.c_str());
    throw InputError(path, why);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = "cannot replace file: " + errnoText();
    ::unlink(tmp.c_str());
    throw InputError(path, why);
  }
  // The rename itself is durable once the folder is synced (some file systems
  // cannot sync a folder and answer EINVAL: nothing more can be done there).
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) throw InputError(path, "saved, but cannot open its folder to sync it: " + errnoText());
  const int rc = ::fsync(dfd);
  const int err = errno;
  ::close(dfd);
  if (rc != 0 && err != EINVAL && err != EROFS)
    throw InputError(path, std::string("saved, but syncing its folder failed: ") + std::strerror(err));
}

std::string readTextFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "file does not exist");
  if (fs::is_directory(path, ec)) throw InputError(path, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json readJsonFile(const std::string& path) {
  const std::string text = readTextFile(path);
  if (text.empty()) throw InputError(path, "file is empty");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double ("1e999",
    // found by gw_fuzz_session): both are a malformed file, not a crash.
    throw InputError(path, std::string("malformed JSON: ") + e.what());
  }
}

}  // namespace gw
