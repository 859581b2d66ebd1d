// See replay.h.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "base/atomic_file.h"
#include "fuzz/harness.h"
#include "fuzz/replay.h"
#include "gtest/gtest.h"

namespace kinoplan {
namespace fuzz {
namespace {

std::vector<std::string>* CorpusDirs() {
  static auto* dirs = new std::vector<std::string>();
  return dirs;
}

TEST(FuzzCorpusReplay, EveryInputKeepsTheContract) {
  ASSERT_FALSE(CorpusDirs()->empty()) << "usage: replay_test CORPUS_DIR...";
  int accepted = 0, refused = 0;
  for (const std::string& dir : *CorpusDirs()) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
    ASSERT_FALSE(ec) << dir << ": " << ec.message();
    ASSERT_FALSE(files.empty()) << dir << ": empty corpus directory";
    std::sort(files.begin(), files.end());
    for (const std::filesystem::path& file : files) {
      absl::StatusOr<std::string> bytes = ReadFile(file.string());
      ASSERT_TRUE(bytes.ok()) << bytes.status();
      const auto* data = reinterpret_cast<const uint8_t*>(bytes->data());
      // A crash or a broken contract aborts here; the line above names the file.
      std::fprintf(stderr, "replay: %s (%zu bytes)\n", file.c_str(), bytes->size());
      LLVMFuzzerTestOneInput(data, bytes->size());
      const Verdict v = CheckInput(data, bytes->size());
      EXPECT_EQ(v.broken, "") << file;
      const std::string name = file.filename().string();
      if (absl::StartsWith(name, "valid")) {
        EXPECT_TRUE(v.accepted) << file << " must be accepted";
      }
      if (absl::StartsWith(name, "bad")) {
        EXPECT_FALSE(v.accepted) << file << " must be refused";
      }
      ++(v.accepted ? accepted : refused);
    }
  }
  std::fprintf(stderr, "replay: %d accepted, %d refused\n", accepted, refused);
  EXPECT_GT(accepted, 0) << "no input of the corpus was accepted";
  EXPECT_GT(refused, 0) << "no input of the corpus was refused";
}

}  // namespace
}  // namespace fuzz
}  // namespace kinoplan

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) kinoplan::fuzz::CorpusDirs()->push_back(argv[i]);
  return RUN_ALL_TESTS();
}
