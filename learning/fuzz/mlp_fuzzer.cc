// Fuzz harness of the model-file reader (learning/mlp_io.h ParseMlp, the
// `.kpnn` format) and of what reads a loaded file's metadata
// (learning/car_model.h ModelConditions). See fuzz/harness.h for the contract.
//
// Each input is parsed twice: as given (reaching the header, size and
// checksum checks), and, when it is at least header + checksum long, with
// its payload size and FNV-1a checksum set to match (so that mutations reach
// the payload decoder instead of dying at the checksum).
//
// Checked on every parse:
//  - a refusal's message starts with the file name and says why;
//  - an accepted file serialises (SerializeMlp) back to the same bytes, the
//    format having one encoding per model; it satisfies the expectation of
//    its own kind and shape and not that of another kind; the network
//    evaluates, and the metadata goes through ModelConditions.
#include <cstring>
#include <string>

#include "absl/strings/str_cat.h"
#include "fuzz/harness.h"
#include "learning/car_model.h"
#include "learning/dataset.h"
#include "learning/mlp.h"
#include "learning/mlp_io.h"

namespace kinoplan {
namespace fuzz {
namespace {

constexpr char kName[] = "fuzz.kpnn";
constexpr size_t kHeader = 24;  // magic, version, reserved, payload size
constexpr size_t kTrailer = 8;  // checksum

void PutU64(uint64_t v, char* p) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<char>((v >> (8 * i)) & 0xff);
}

// `bytes` with the payload size and checksum fields rewritten to fit.
std::string WithConsistentFraming(std::string bytes) {
  const size_t payload = bytes.size() - kHeader - kTrailer;
  PutU64(payload, &bytes[16]);
  PutU64(Fnv1a64(absl::string_view(bytes).substr(kHeader, payload)),
         &bytes[kHeader + payload]);
  return bytes;
}

// Parses `bytes`; records a breach in `v`; true when accepted.
bool CheckOne(const std::string& bytes, Verdict* v) {
  const absl::StatusOr<MlpFile> file = ParseMlp(bytes, kName);
  if (!file.ok()) {
    CheckRefusalNames(file.status().message(), kName, v);
    return false;
  }
  const absl::StatusOr<std::string> written = SerializeMlp(*file);
  if (!written.ok()) {
    v->Break(absl::StrCat("an accepted model does not serialise: ", written.status().message()));
    return true;
  }
  if (*written != bytes) v->Break("an accepted model serialises to different bytes");
  const Mlp& net = file->net;
  const MlpExpectation own{file->kind, net.input_dim(), net.output_dim()};
  if (!ParseMlp(bytes, kName, own).ok()) v->Break("refused with its own kind and shape");
  const absl::StatusOr<MlpFile> other = ParseMlp(bytes, kName, {file->kind + "?", -1, -1});
  if (other.ok()) {
    v->Break("accepted with another kind");
  } else {
    CheckRefusalNames(other.status().message(), kName, v);
  }
  MlpWorkspace ws(net);
  Eigen::VectorXd y(net.output_dim());
  net.Evaluate(net.input_mean(), &ws, y);
  CarPffModels models;
  models.controller_metadata = file->metadata;
  (void)ModelConditions(models).max_radius();
  return true;
}

}  // namespace

Verdict CheckInput(const uint8_t* data, size_t size) {
  Verdict v;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  v.accepted = CheckOne(bytes, &v);
  if (size >= kHeader + kTrailer) {
    const std::string framed = WithConsistentFraming(bytes);
    if (framed != bytes) CheckOne(framed, &v);
  }
  return v;
}

}  // namespace fuzz
}  // namespace kinoplan

KINOPLAN_FUZZ_TARGET()
