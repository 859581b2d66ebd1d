#include "learning/mlp_io.h"

#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "base/atomic_file.h"
#include "learning/dataset.h"  // Fnv1a64, the checksum of both formats
#include "gtest/gtest.h"

namespace kinoplan {
namespace {

std::string TmpPath(const std::string& name) {
  const char* dir = std::getenv("TEST_TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/" + name;
}

MlpFile ControllerFile() {
  std::mt19937_64 rng(21);
  MlpFile file;
  file.kind = "kinoplan.test.controller";
  file.metadata = R"({"features": ["a", "b", "c"]})";
  file.net = Mlp::Create({3, 16, 8, 2}, Activation::kTanh, &rng);
  std::normal_distribution<double> normal;
  for (MlpLayer& layer : file.net.mutable_layers()) {
    for (Eigen::Index i = 0; i < layer.bias.size(); ++i) layer.bias[i] = normal(rng);
  }
  EXPECT_TRUE(file.net
                  .SetNormalization(Eigen::Vector3d(0.1, 0.2, M_PI), Eigen::Vector3d(1, 2, 3),
                                    Eigen::Vector2d(-1, 1e-300), Eigen::Vector2d(5, 1e-7))
                  .ok());
  return file;
}

bool BitEqual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(MlpIoTest, SaveLoadRoundTripsBitExactly) {
  const MlpFile file = ControllerFile();
  const std::string path = TmpPath("controller.kpnn");
  ASSERT_TRUE(SaveMlp(path, file).ok());
  absl::StatusOr<MlpFile> loaded = LoadMlp(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->kind, file.kind);
  EXPECT_EQ(loaded->metadata, file.metadata);
  ASSERT_EQ(loaded->net.num_layers(), file.net.num_layers());
  for (int l = 0; l < file.net.num_layers(); ++l) {
    EXPECT_TRUE(BitEqual(loaded->net.layers()[l].weight, file.net.layers()[l].weight));
    EXPECT_TRUE(BitEqual(loaded->net.layers()[l].bias, file.net.layers()[l].bias));
    EXPECT_EQ(loaded->net.layers()[l].activation, file.net.layers()[l].activation);
  }
  EXPECT_TRUE(BitEqual(loaded->net.input_mean(), file.net.input_mean()));
  EXPECT_TRUE(BitEqual(loaded->net.output_std(), file.net.output_std()));
  EXPECT_TRUE(loaded->net == file.net);
  // Re-serialising gives the same bytes.
  absl::StatusOr<std::string> again = SerializeMlp(*loaded);
  absl::StatusOr<std::string> original = ReadFile(path);
  ASSERT_TRUE(again.ok() && original.ok());
  EXPECT_EQ(*again, *original);
}

TEST(MlpIoTest, EveryTruncationIsRefusedNamingTheFile) {
  const std::string bytes = *SerializeMlp(ControllerFile());
  for (size_t n = 0; n < bytes.size(); ++n) {
    absl::StatusOr<MlpFile> r = ParseMlp(bytes.substr(0, n), "short.kpnn");
    ASSERT_FALSE(r.ok()) << n;
    EXPECT_NE(r.status().message().find("short.kpnn"), std::string::npos);
    EXPECT_NE(r.status().message().find("truncated"), std::string::npos)
        << n << ": " << r.status();
  }
  EXPECT_FALSE(ParseMlp(bytes + "x", "long.kpnn").ok());
}

TEST(MlpIoTest, EveryFlippedByteIsRefused) {
  const std::string bytes = *SerializeMlp(ControllerFile());
  for (size_t i = 0; i < bytes.size(); ++i) {
    std::string bad = bytes;
    bad[i] ^= 0x10;
    absl::StatusOr<MlpFile> r = ParseMlp(bad, "flipped.kpnn");
    ASSERT_FALSE(r.ok()) << "byte " << i;
    EXPECT_NE(r.status().message().find("flipped.kpnn"), std::string::npos);
  }
  std::string bad = bytes;
  bad[bytes.size() / 2] ^= 1;
  EXPECT_NE(ParseMlp(bad, "f").status().message().find("checksum"), std::string::npos);
}

TEST(MlpIoTest, WrongKindOrShapeIsRefused) {
  const std::string path = TmpPath("controller2.kpnn");
  ASSERT_TRUE(SaveMlp(path, ControllerFile()).ok());
  // A cost-to-go model with another input size is expected: refused.
  MlpExpectation cost_to_go{"kinoplan.test.cost_to_go", 4, 1};
  absl::StatusOr<MlpFile> r = LoadMlp(path, cost_to_go);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find(path), std::string::npos);
  EXPECT_NE(r.status().message().find("expected"), std::string::npos);
  // Right kind, wrong sizes.
  r = LoadMlp(path, {"kinoplan.test.controller", 4, -1});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("3 inputs, expected 4"), std::string::npos) << r.status();
  r = LoadMlp(path, {"", 3, 1});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("outputs"), std::string::npos) << r.status();
  // Exactly what it is: accepted.
  EXPECT_TRUE(LoadMlp(path, {"kinoplan.test.controller", 3, 2}).ok());
}

TEST(MlpIoTest, BadMagicVersionAndMissingFile) {
  std::string bytes = *SerializeMlp(ControllerFile());
  std::string magic = bytes;
  magic[0] = 'X';
  EXPECT_NE(ParseMlp(magic, "m").status().message().find("magic"), std::string::npos);
  std::string version = bytes;
  version[8] = 2;
  EXPECT_NE(ParseMlp(version, "v").status().message().find("version 2"), std::string::npos);
  absl::StatusOr<MlpFile> missing = LoadMlp(TmpPath("does_not_exist.kpnn"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("does_not_exist.kpnn"), std::string::npos);
}

TEST(MlpIoTest, InvalidModelsAreNotWritten) {
  MlpFile file = ControllerFile();
  file.kind.clear();
  EXPECT_FALSE(SaveMlp(TmpPath("nokind.kpnn"), file).ok());
  file = ControllerFile();
  file.net.mutable_layers()[0].weight(0, 0) = std::nan("");
  EXPECT_FALSE(SaveMlp(TmpPath("nan.kpnn"), file).ok());
}

// Found while writing the fuzz harness (learning/fuzz/), confirmed with it
// (ASan: out of memory): the reader allocated each layer's weights before
// checking that the payload holds them, so a corrupt size field made it
// allocate up to 32 GiB (std::bad_alloc). The trigger needs about 1 MiB of
// payload, more than libFuzzer's inputs, hence this test.
// Here sizes 1-65536-65536-1 with the first layer's numbers present (1 MiB)
// would allocate 32 GiB for the second layer: refused up front instead.
TEST(MlpIoTest, AShapeThePayloadDoesNotHoldIsRefusedBeforeAllocating) {
  std::string payload;
  const auto u32 = [&payload](uint32_t v) {
    for (int i = 0; i < 4; ++i) payload.push_back(static_cast<char>(v >> (8 * i)));
  };
  u32(4);
  payload += "kind";
  u32(0);                                     // no metadata
  u32(3);                                     // layers
  for (uint32_t n : {1u, 65536u, 65536u, 1u}) u32(n);
  for (int l = 0; l < 3; ++l) u32(0);         // identity
  payload.append(8 * (4 + 2 * 65536), '\0');  // normalisation and the first layer
  std::string bytes("KPMLP\0\r\n", 8);
  const auto u64 = [&bytes](uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>(v >> (8 * i)));
  };
  bytes.append(std::string("\1\0\0\0\0\0\0\0", 8));  // version 1, reserved 0
  u64(payload.size());
  bytes += payload;
  u64(Fnv1a64(payload));
  absl::StatusOr<MlpFile> r = ParseMlp(bytes, "huge.kpnn");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("huge.kpnn: layer sizes 1-65536-65536-1 need"),
            std::string::npos)
      << r.status();
}

}  // namespace
}  // namespace kinoplan
