#include "base/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"

namespace kinoplan {

namespace {

std::string TempPath(const std::string& path) { return absl::StrCat(path, ".tmp.", ::getpid()); }

// Writes and fsyncs the temporary of `path`; on failure removes it.
absl::Status WriteTemp(const std::string& path, absl::string_view contents) {
  const std::string tmp = TempPath(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    return absl::UnavailableError(
        absl::StrCat(path, ": cannot write: ", std::strerror(errno)));
  }
  const size_t written = std::fwrite(contents.data(), 1, contents.size(), f);
  const bool ok = written == contents.size() && std::fflush(f) == 0 &&
                  ::fsync(::fileno(f)) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    return absl::UnavailableError(
        absl::StrCat(path, ": write failed: ", std::strerror(err)));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status WriteFileAtomically(const std::string& path, absl::string_view contents) {
  return WriteFilesAtomically({{path, std::string(contents)}});
}

absl::Status WriteFilesAtomically(
    const std::vector<std::pair<std::string, std::string>>& files) {
  for (size_t i = 0; i < files.size(); ++i) {
    if (absl::Status s = WriteTemp(files[i].first, files[i].second); !s.ok()) {
      for (size_t j = 0; j < i; ++j) std::remove(TempPath(files[j].first).c_str());
      return s;
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string tmp = TempPath(files[i].first);
    if (std::rename(tmp.c_str(), files[i].first.c_str()) != 0) {
      const int rename_err = errno;
      for (size_t j = i; j < files.size(); ++j) std::remove(TempPath(files[j].first).c_str());
      return absl::UnavailableError(absl::StrCat(files[i].first, ": cannot rename into place: ",
                                                 std::strerror(rename_err)));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::NotFoundError(absl::StrCat(path, ": cannot open: ", std::strerror(errno)));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    return absl::UnavailableError(absl::StrCat(path, ": read failed"));
  }
  return ss.str();
}

}  // namespace kinoplan
