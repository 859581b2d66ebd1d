// Fuzz harness of the data-set reader (learning/dataset.h DecodeDataset and
// DecodePartialDataset, the `.kpds` format: header block, record blocks, end
// block). See fuzz/harness.h for the contract.
//
// Each input is decoded as given, and again with every block checksum (and
// the end block's record count and checksum) recomputed over the block
// framing the bytes declare, so that mutations reach the field decoders
// instead of dying at a checksum.
//
// Checked on every decode:
//  - a refusal's message starts with the file name and says why;
//  - the two readers agree: a file DecodeDataset accepts, DecodePartialDataset
//    accepts as complete with every byte valid; one that DecodePartialDataset
//    accepts as incomplete, DecodeDataset refuses, and its valid and dropped
//    bytes add up to the file;
//  - what is accepted re-encodes (EncodeHeaderBlock, EncodeRecordBlock) to the
//    same bytes, the format having one encoding per data set; it passes
//    ValidateDatasetHeader / ValidateDatasetTrajectory; the valid prefix of
//    an incomplete file decodes to the same records with nothing dropped;
//    FlattenSamples gives one column per sample and cost-to-go 0 at the end
//    of every trajectory.
#include <cstring>
#include <string>

#include "absl/strings/str_cat.h"
#include "fuzz/harness.h"
#include "learning/dataset.h"

namespace kinoplan {
namespace fuzz {
namespace {

constexpr char kName[] = "fuzz.kpds";

uint64_t GetU64(const std::string& b, size_t at) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t{static_cast<unsigned char>(b[at + i])} << (8 * i);
  return v;
}
void PutU64(uint64_t v, std::string* b, size_t at) {
  for (int i = 0; i < 8; ++i) (*b)[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
}

// Recomputes the checksum of each block whose declared length fits in the
// bytes, and the end block's count and checksum (format in dataset.h).
std::string WithConsistentChecksums(std::string b) {
  if (b.size() < 16 || b.compare(0, 4, "KPDS") != 0) return b;
  uint64_t len = GetU64(b, 8);
  if (len > b.size() || b.size() - 16 < len + 8) return b;
  PutU64(Fnv1a64(absl::string_view(b).substr(16, len)), &b, 16 + len);
  size_t pos = 16 + len + 8;
  std::string sums;  // the end block's checksum input after the count
  uint64_t records = 0;
  while (b.size() - pos >= 4) {
    if (b.compare(pos, 4, "KPND") == 0) {
      if (b.size() - pos < 20) break;
      std::string input(8, '\0');
      PutU64(records, &input, 0);
      input += sums;
      PutU64(records, &b, pos + 4);
      PutU64(Fnv1a64(input), &b, pos + 12);
      break;
    }
    if (b.compare(pos, 4, "KPTR") != 0 || b.size() - pos < 12) break;
    len = GetU64(b, pos + 4);
    if (len > b.size() || b.size() - pos < 12 + len + 8) break;
    const uint64_t sum = Fnv1a64(absl::string_view(b).substr(pos + 12, len));
    PutU64(sum, &b, pos + 12 + len);
    sums.append(b, pos + 12 + len, 8);
    ++records;
    pos += 12 + len + 8;
  }
  return b;
}

std::string Encode(const Dataset& ds) {
  std::string s = EncodeHeaderBlock(ds.header);
  for (const DatasetTrajectory& tr : ds.trajectories) s += EncodeRecordBlock(ds.header, tr);
  return s;
}

// The properties of an accepted data set whose blocks before the end block
// are `prefix`.
void CheckAccepted(const Dataset& ds, absl::string_view prefix, Verdict* v) {
  if (Encode(ds) != prefix) v->Break("an accepted data set re-encodes to different bytes");
  if (!ValidateDatasetHeader(ds.header).ok()) v->Break("accepted header does not validate");
  size_t samples = 0;
  for (const DatasetTrajectory& tr : ds.trajectories) {
    if (!ValidateDatasetTrajectory(ds.header, tr).ok()) {
      v->Break(absl::StrCat("accepted trajectory ", tr.index, " does not validate"));
    }
    samples += tr.t.size();
  }
  const FlatSamples flat = FlattenSamples(ds);
  if (static_cast<size_t>(flat.states.cols()) != samples ||
      static_cast<size_t>(flat.cost_to_go.size()) != samples) {
    v->Break("FlattenSamples does not give one column per sample");
    return;
  }
  size_t end = 0;
  for (const DatasetTrajectory& tr : ds.trajectories) {
    end += tr.t.size();
    if (flat.cost_to_go[end - 1] != 0.0) v->Break("cost-to-go at a trajectory's end is not 0");
  }
}

// Decodes `b` both ways; true when DecodeDataset accepts it.
bool CheckOne(const std::string& b, Verdict* v) {
  const absl::StatusOr<Dataset> full = DecodeDataset(b, kName);
  const absl::StatusOr<PartialDataset> part = DecodePartialDataset(b, kName);
  if (!full.ok()) CheckRefusalNames(full.status().message(), kName, v);
  if (!part.ok()) CheckRefusalNames(part.status().message(), kName, v);
  if (full.ok()) {
    if (!part.ok() || !part->complete || part->valid_bytes != b.size() ||
        part->dataset.trajectories.size() != full->trajectories.size()) {
      v->Break("DecodeDataset accepts a file DecodePartialDataset does not see as complete");
    }
    CheckAccepted(*full, absl::string_view(b).substr(0, b.size() - 20), v);
  } else if (part.ok()) {
    if (part->complete) {
      v->Break("DecodePartialDataset sees a complete file that DecodeDataset refuses");
    } else if (part->valid_bytes + part->dropped_bytes != b.size()) {
      v->Break("valid and dropped bytes of an incomplete file do not add up to its size");
    } else {
      const absl::string_view prefix = absl::string_view(b).substr(0, part->valid_bytes);
      CheckAccepted(part->dataset, prefix, v);
      const absl::StatusOr<PartialDataset> again = DecodePartialDataset(prefix, kName);
      if (!again.ok() || again->complete || again->dropped_bytes != 0 ||
          again->dataset.trajectories.size() != part->dataset.trajectories.size()) {
        v->Break("the valid prefix of an incomplete file does not decode to the same records");
      }
    }
  }
  return full.ok();
}

}  // namespace

Verdict CheckInput(const uint8_t* data, size_t size) {
  Verdict v;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  v.accepted = CheckOne(bytes, &v);
  const std::string fixed = WithConsistentChecksums(bytes);
  if (fixed != bytes) CheckOne(fixed, &v);
  return v;
}

}  // namespace fuzz
}  // namespace kinoplan

KINOPLAN_FUZZ_TARGET()
