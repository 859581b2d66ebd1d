#include "learning/mlp_io.h"

#include <cstdint>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "base/atomic_file.h"

namespace kinoplan {
namespace {

constexpr char kMagic[8] = {'K', 'P', 'M', 'L', 'P', '\0', '\r', '\n'};
constexpr size_t kHeaderSize = 24;
constexpr uint32_t kMaxLayers = 64;
constexpr uint32_t kMaxWidth = 65536;
constexpr uint32_t kMaxString = 1 << 20;

void PutU32(uint32_t v, std::string* out) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void PutU64(uint64_t v, std::string* out) {
  for (int i = 0; i < 8; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void PutDouble(double d, std::string* out) {
  uint64_t bits;
  std::memcpy(&bits, &d, sizeof bits);
  PutU64(bits, out);
}
void PutString(const std::string& s, std::string* out) {
  PutU32(static_cast<uint32_t>(s.size()), out);
  out->append(s);
}
template <class M>
void PutMatrix(const M& m, std::string* out) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) PutDouble(m(i, j), out);
  }
}

uint64_t GetU64(const unsigned char* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}
uint32_t GetU32(const unsigned char* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(p[i]) << (8 * i);
  return v;
}

// Sequential reader over the payload; every read is bounds-checked.
class Reader {
 public:
  Reader(const std::string& bytes, size_t begin, size_t end, const std::string& name)
      : bytes_(bytes), pos_(begin), end_(end), name_(name) {}

  absl::Status U32(const char* field, uint32_t* v) {
    if (absl::Status s = Need(4, field); !s.ok()) return s;
    *v = GetU32(Data());
    pos_ += 4;
    return absl::OkStatus();
  }
  absl::Status String(const char* field, std::string* s) {
    uint32_t n;
    if (absl::Status st = U32(field, &n); !st.ok()) return st;
    if (n > kMaxString) return Error(absl::StrCat(field, " length ", n, " is too large"));
    if (absl::Status st = Need(n, field); !st.ok()) return st;
    s->assign(bytes_, pos_, n);
    pos_ += n;
    return absl::OkStatus();
  }
  // Resizes `m` to rows x cols and reads it, after checking that the
  // payload holds it (a corrupt shape must not allocate).
  template <class M>
  absl::Status Matrix(const char* field, Eigen::Index rows, Eigen::Index cols, M* m) {
    const size_t n = static_cast<size_t>(rows) * static_cast<size_t>(cols);
    if (absl::Status s = Need(8 * n, field); !s.ok()) return s;
    if constexpr (M::ColsAtCompileTime == 1) {
      m->resize(rows);
    } else {
      m->resize(rows, cols);
    }
    for (Eigen::Index j = 0; j < m->cols(); ++j) {
      for (Eigen::Index i = 0; i < m->rows(); ++i) {
        const uint64_t bits = GetU64(Data());
        double d;
        std::memcpy(&d, &bits, sizeof d);
        (*m)(i, j) = d;
        pos_ += 8;
      }
    }
    return absl::OkStatus();
  }
  bool AtEnd() const { return pos_ == end_; }
  size_t Remaining() const { return end_ - pos_; }
  absl::Status Error(const std::string& why) const {
    return absl::InvalidArgumentError(absl::StrCat(name_, ": ", why));
  }

 private:
  const unsigned char* Data() const {
    return reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_;
  }
  absl::Status Need(size_t n, const char* field) const {
    if (end_ - pos_ < n) {
      return Error(absl::StrCat("payload ends inside ", field, " (corrupt file)"));
    }
    return absl::OkStatus();
  }

  const std::string& bytes_;
  size_t pos_;
  size_t end_;
  const std::string& name_;
};

// 64-bit FNV-1a (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
uint64_t PayloadChecksum(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

absl::StatusOr<std::string> SerializeMlp(const MlpFile& file) {
  if (file.kind.empty()) return absl::InvalidArgumentError("mlp file: empty kind");
  if (file.kind.size() > kMaxString || file.metadata.size() > kMaxString) {
    return absl::InvalidArgumentError("mlp file: kind or metadata too long");
  }
  if (absl::Status s = file.net.Validate(); !s.ok()) return s;
  const Mlp& net = file.net;
  std::string payload;
  PutString(file.kind, &payload);
  PutString(file.metadata, &payload);
  PutU32(static_cast<uint32_t>(net.num_layers()), &payload);
  for (int n : net.sizes()) PutU32(static_cast<uint32_t>(n), &payload);
  for (const MlpLayer& layer : net.layers()) {
    PutU32(static_cast<uint32_t>(layer.activation), &payload);
  }
  PutMatrix(net.input_mean(), &payload);
  PutMatrix(net.input_std(), &payload);
  PutMatrix(net.output_mean(), &payload);
  PutMatrix(net.output_std(), &payload);
  for (const MlpLayer& layer : net.layers()) {
    PutMatrix(layer.weight, &payload);
    PutMatrix(layer.bias, &payload);
  }
  std::string out(kMagic, sizeof kMagic);
  PutU32(kMlpFormatVersion, &out);
  PutU32(0, &out);
  PutU64(payload.size(), &out);
  out += payload;
  PutU64(PayloadChecksum(payload), &out);
  return out;
}

absl::StatusOr<MlpFile> ParseMlp(const std::string& bytes, const std::string& name,
                                 const MlpExpectation& expect) {
  const auto error = [&](const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat(name, ": ", why));
  };
  if (bytes.size() < kHeaderSize) {
    return error(absl::StrCat("truncated: ", bytes.size(),
                              " bytes, shorter than the 24-byte header"));
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    return error("not a kinoplan.mlp file (bad magic)");
  }
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const uint32_t version = GetU32(p + 8);
  if (version != kMlpFormatVersion) {
    return error(absl::StrCat("format version ", version, " is not supported (this build reads ",
                              kMlpFormatVersion, ")"));
  }
  if (GetU32(p + 12) != 0) return error("reserved header field is not 0 (corrupt file)");
  const uint64_t payload_size = GetU64(p + 16);
  const uint64_t expected_size = kHeaderSize + payload_size + 8;
  if (payload_size > bytes.size() || bytes.size() != expected_size) {
    return error(absl::StrCat(bytes.size() < expected_size ? "truncated" : "trailing bytes",
                              ": ", bytes.size(), " bytes, the header says ", expected_size));
  }
  const std::string payload = bytes.substr(kHeaderSize, payload_size);
  const uint64_t stored = GetU64(p + kHeaderSize + payload_size);
  if (PayloadChecksum(payload) != stored) {
    return error("checksum mismatch: the file is corrupt");
  }

  Reader r(bytes, kHeaderSize, kHeaderSize + payload_size, name);
  MlpFile file;
  if (absl::Status s = r.String("kind", &file.kind); !s.ok()) return s;
  if (absl::Status s = r.String("metadata", &file.metadata); !s.ok()) return s;
  uint32_t layers;
  if (absl::Status s = r.U32("layer count", &layers); !s.ok()) return s;
  if (layers < 1 || layers > kMaxLayers) {
    return error(absl::StrCat("layer count ", layers, " out of range [1, ", kMaxLayers, "]"));
  }
  std::vector<int> sizes(layers + 1);
  for (uint32_t l = 0; l <= layers; ++l) {
    uint32_t n;
    if (absl::Status s = r.U32("layer sizes", &n); !s.ok()) return s;
    if (n < 1 || n > kMaxWidth) return error(absl::StrCat("layer size ", n, " out of range"));
    sizes[l] = static_cast<int>(n);
  }
  std::vector<MlpLayer> net_layers(layers);
  for (uint32_t l = 0; l < layers; ++l) {
    uint32_t a;
    if (absl::Status s = r.U32("activations", &a); !s.ok()) return s;
    if (a > 2) return error(absl::StrCat("layer ", l, " has unknown activation ", a));
    net_layers[l].activation = static_cast<Activation>(a);
  }
  // The numbers the shape needs, checked against the payload before
  // anything is allocated (at most 64 x 65536^2 weights: no overflow).
  const auto u64 = [](int n) { return static_cast<uint64_t>(n); };
  uint64_t numbers = 2 * u64(sizes.front()) + 2 * u64(sizes.back());
  for (uint32_t l = 0; l < layers; ++l) numbers += u64(sizes[l + 1]) * (u64(sizes[l]) + 1);
  if (numbers * 8 != r.Remaining()) {
    return error(absl::StrCat("layer sizes ", absl::StrJoin(sizes, "-"), " need ", numbers * 8,
                              " bytes of normalisation, weights and biases, the payload has ",
                              r.Remaining(), " (corrupt file)"));
  }
  const int n_in = sizes.front(), n_out = sizes.back();
  Eigen::VectorXd in_mean, in_std, out_mean, out_std;
  if (absl::Status s = r.Matrix("input mean", n_in, 1, &in_mean); !s.ok()) return s;
  if (absl::Status s = r.Matrix("input std", n_in, 1, &in_std); !s.ok()) return s;
  if (absl::Status s = r.Matrix("output mean", n_out, 1, &out_mean); !s.ok()) return s;
  if (absl::Status s = r.Matrix("output std", n_out, 1, &out_std); !s.ok()) return s;
  for (uint32_t l = 0; l < layers; ++l) {
    MlpLayer& layer = net_layers[l];
    if (absl::Status s = r.Matrix("weights", sizes[l + 1], sizes[l], &layer.weight); !s.ok()) {
      return s;
    }
    if (absl::Status s = r.Matrix("biases", sizes[l + 1], 1, &layer.bias); !s.ok()) return s;
  }
  if (!r.AtEnd()) return error("payload has unread bytes (corrupt file)");

  // Assemble through the public API so the usual validation applies.
  std::mt19937_64 unused(0);
  file.net = Mlp::Create(sizes, Activation::kIdentity, &unused);
  file.net.mutable_layers() = std::move(net_layers);
  if (absl::Status s = file.net.SetNormalization(in_mean, in_std, out_mean, out_std); !s.ok()) {
    return error(std::string(s.message()));
  }
  if (absl::Status s = file.net.Validate(); !s.ok()) return error(std::string(s.message()));

  if (!expect.kind.empty() && file.kind != expect.kind) {
    return error(absl::StrCat("holds a \"", file.kind, "\" model, expected \"", expect.kind,
                              "\""));
  }
  if (expect.input_dim >= 0 && file.net.input_dim() != expect.input_dim) {
    return error(absl::StrCat("model takes ", file.net.input_dim(), " inputs, expected ",
                              expect.input_dim));
  }
  if (expect.output_dim >= 0 && file.net.output_dim() != expect.output_dim) {
    return error(absl::StrCat("model gives ", file.net.output_dim(), " outputs, expected ",
                              expect.output_dim));
  }
  return file;
}

absl::Status SaveMlp(const std::string& path, const MlpFile& file) {
  absl::StatusOr<std::string> bytes = SerializeMlp(file);
  if (!bytes.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", bytes.status().message()));
  }
  return WriteFileAtomically(path, *bytes);
}

absl::StatusOr<MlpFile> LoadMlp(const std::string& path, const MlpExpectation& expect) {
  absl::StatusOr<std::string> bytes = ReadFile(path);
  if (!bytes.ok()) return bytes.status();
  return ParseMlp(*bytes, path, expect);
}

}  // namespace kinoplan
