// Saving and loading an Mlp: a small, versioned, checksummed binary file.
//
//   MlpFile file{"kinoplan.car.controller", R"({"features": "..."})", net};
//   absl::Status s = SaveMlp("models/car/controller.kpnn", file);
//   MlpExpectation want{"kinoplan.car.controller", /*input_dim=*/3, /*output_dim=*/2};
//   absl::StatusOr<MlpFile> loaded = LoadMlp("models/car/controller.kpnn", want);
//
// File format `kinoplan.mlp/1` (all integers little-endian, doubles IEEE-754
// binary64 little-endian, so a round trip is bit-exact):
//
//   offset  size  field
//   0       8     magic "KPMLP\0\r\n"
//   8       4     uint32 format version (1)
//   12      4     uint32 reserved (0)
//   16      8     uint64 payload size P in bytes
//   24      P     payload
//   24+P    8     uint64 FNV-1a-64 checksum of the payload bytes
//
// Payload:
//   uint32 kind length K, K bytes kind (what the model is for, e.g.
//          "kinoplan.car.controller"; checked by LoadMlp's expectation)
//   uint32 metadata length M, M bytes metadata (free UTF-8, e.g. JSON with
//          the input features and how the model was trained)
//   uint32 number of layers L (1..64)
//   L+1 x uint32 layer sizes n_0..n_L (each 1..65536)
//   L x uint32 activations (0 identity, 1 tanh, 2 relu; the last must be 0)
//   n_0 doubles input mean, n_0 input std, n_L output mean, n_L output std
//   for each layer l: n_l x n_{l-1} doubles weight (column-major), n_l bias
//
// The file size must be exactly 32 + P and the payload must be consumed
// exactly; any flipped byte changes the FNV-1a checksum. Refusals are
// InvalidArgument (NotFound for a missing file) with a message that names
// the file and the reason (truncated, bad magic, version, checksum, shape).
#ifndef KINOPLAN_LEARNING_MLP_IO_H_
#define KINOPLAN_LEARNING_MLP_IO_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "learning/mlp.h"

namespace kinoplan {

inline constexpr int kMlpFormatVersion = 1;

struct MlpFile {
  std::string kind;      // what the model is for; must be non-empty
  std::string metadata;  // free text (JSON by convention)
  Mlp net;
};

// What a caller requires of a file it loads. Empty / -1 fields are not checked.
struct MlpExpectation {
  std::string kind;     // required kind, exactly
  int input_dim = -1;   // required input size
  int output_dim = -1;  // required output size
};

// The file's bytes; InvalidArgument if the net or kind is invalid.
absl::StatusOr<std::string> SerializeMlp(const MlpFile& file);
// Parses bytes (`name` is used in messages, usually the path).
absl::StatusOr<MlpFile> ParseMlp(const std::string& bytes, const std::string& name,
                                 const MlpExpectation& expect = {});

// Writes atomically (//base:atomic_file).
absl::Status SaveMlp(const std::string& path, const MlpFile& file);
absl::StatusOr<MlpFile> LoadMlp(const std::string& path, const MlpExpectation& expect = {});

}  // namespace kinoplan

#endif  // KINOPLAN_LEARNING_MLP_IO_H_
