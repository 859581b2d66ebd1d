#include "base/atomic_file.h"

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

}  // namespace
}  // namespace kinoplan
