#include "base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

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

absl::StatusOr<std::string> ReadFile(const std::string& path, int64_t max_bytes,
                                     absl::string_view what) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    const std::string m = absl::StrCat(path, ": cannot open: ", std::strerror(err));
    if (err == ENOENT || err == ENOTDIR) return absl::NotFoundError(m);
    if (err == EACCES || err == EPERM) return absl::PermissionDeniedError(m);
    return absl::UnavailableError(m);
  }
  const auto too_large = [&](int64_t size) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", size, " bytes, more than the ",
                                                   max_bytes, "-byte limit",
                                                   what.empty() ? "" : " of ", what));
  };
  struct stat st;
  if (::fstat(fd, &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      ::close(fd);
      return absl::InvalidArgumentError(absl::StrCat(path, ": is a directory, not a file"));
    }
    if (S_ISREG(st.st_mode) && st.st_size > max_bytes) {
      ::close(fd);
      return too_large(st.st_size);
    }
  }
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int err = errno;
      ::close(fd);
      return absl::UnavailableError(absl::StrCat(path, ": read failed: ", std::strerror(err)));
    }
    if (got == 0) break;
    // A file that grows while read, or one that is not a regular file.
    if (static_cast<int64_t>(out.size()) + got > max_bytes) {
      ::close(fd);
      return too_large(static_cast<int64_t>(out.size()) + got);
    }
    out.append(buf, static_cast<size_t>(got));
  }
  ::close(fd);
  return out;
}

}  // namespace kinoplan
