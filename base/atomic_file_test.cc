#include "base/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "gtest/gtest.h"

namespace kinoplan {
namespace {

std::string TempDir() {
  const char* d = std::getenv("TEST_TMPDIR");
  return d != nullptr ? d : "/tmp";
}

TEST(AtomicFileTest, WritesAndReadsBack) {
  const std::string path = TempDir() + "/a.txt";
  ASSERT_TRUE(WriteFileAtomically(path, "hello\n").ok());
  ASSERT_TRUE(WriteFileAtomically(path, "second").ok());
  auto text = ReadFile(path);
  ASSERT_TRUE(text.ok()) << text.status();
  EXPECT_EQ(*text, "second");
  // Nothing but the file itself is left in the folder.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(TempDir())) {
    if (e.path().filename().string().rfind("a.txt", 0) == 0) ++entries;
  }
  EXPECT_EQ(entries, 1);
}

TEST(AtomicFileTest, UnwritableFolderIsAnErrorNamingThePath) {
  const std::string path = TempDir() + "/no/such/dir/a.txt";
  absl::Status s = WriteFileAtomically(path, "x");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find(path), std::string::npos) << s;
}

TEST(AtomicFileTest, WritesASetOfFiles) {
  const std::string a = TempDir() + "/set_a.json", b = TempDir() + "/set_b.svg";
  ASSERT_TRUE(WriteFilesAtomically({{a, "{}"}, {b, "<svg/>"}}).ok());
  EXPECT_EQ(*ReadFile(a), "{}");
  EXPECT_EQ(*ReadFile(b), "<svg/>");
}

TEST(AtomicFileTest, AFailedMemberOfASetLeavesEveryOldFileAndNoTemporary) {
  const std::string a = TempDir() + "/keep_a.txt";
  const std::string bad = TempDir() + "/no/such/dir/b.txt";
  ASSERT_TRUE(WriteFileAtomically(a, "old").ok());
  absl::Status s = WriteFilesAtomically({{a, "new"}, {bad, "x"}});
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find(bad), std::string::npos) << s;
  EXPECT_EQ(*ReadFile(a), "old");  // the first member was not renamed over it
  for (const auto& e : std::filesystem::directory_iterator(TempDir())) {
    EXPECT_EQ(e.path().filename().string().find("keep_a.txt.tmp"), std::string::npos)
        << e.path();
  }
}

TEST(AtomicFileTest, MissingFileIsNotFound) {
  auto text = ReadFile(TempDir() + "/missing.json");
  EXPECT_EQ(text.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(text.status().message().find("missing.json"), std::string::npos);
}

TEST(AtomicFileTest, DirectoryIsRefusedAsADirectory) {
  auto text = ReadFile(TempDir());
  EXPECT_EQ(text.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(text.status().message(), TempDir() + ": is a directory, not a file");
}

TEST(AtomicFileTest, UnreadableFileIsPermissionDenied) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads a file of mode 000";
  const std::string path = TempDir() + "/secret.json";
  ASSERT_TRUE(WriteFileAtomically(path, "{}").ok());
  ASSERT_EQ(::chmod(path.c_str(), 0), 0);
  auto text = ReadFile(path);
  EXPECT_EQ(text.status().code(), absl::StatusCode::kPermissionDenied);
  EXPECT_EQ(text.status().message(), path + ": cannot open: Permission denied");
}

TEST(AtomicFileTest, ReadErrorIsUnavailableNamingThePath) {
  // Reading /proc/self/mem at offset 0 fails with EIO (address 0 is unmapped).
  auto text = ReadFile("/proc/self/mem");
  EXPECT_EQ(text.status().code(), absl::StatusCode::kUnavailable);
  EXPECT_EQ(text.status().message(), "/proc/self/mem: read failed: Input/output error");
}

TEST(AtomicFileTest, FileLargerThanTheLimitIsRefusedBeforeReading) {
  const std::string path = TempDir() + "/big.txt";
  ASSERT_TRUE(WriteFileAtomically(path, std::string(1001, 'x')).ok());
  EXPECT_TRUE(ReadFile(path, 1001).ok());
  auto text = ReadFile(path, 1000);
  EXPECT_EQ(text.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(text.status().message(), path + ": 1001 bytes, more than the 1000-byte limit");
  EXPECT_EQ(ReadFile(path, 1000, "a test file").status().message(),
            path + ": 1001 bytes, more than the 1000-byte limit of a test file");
}

TEST(AtomicFileTest, StreamLargerThanTheLimitIsRefusedWhileReading) {
  // /dev/zero is not a regular file: its size is known only by reading.
  auto text = ReadFile("/dev/zero", 100000);
  EXPECT_EQ(text.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(text.status().message().find("/dev/zero: "), std::string::npos);
  EXPECT_NE(text.status().message().find("more than the 100000-byte limit"), std::string::npos);
}

}  // namespace
}  // namespace kinoplan
