// The corpus replay test (gcc, part of `bazel test //...`): every file of a
// harness's corpus directories goes through the harness's libFuzzer entry
// point LLVMFuzzerTestOneInput (no crash, no broken contract) and through
// CheckInput, whose verdict is asserted here with the file's name.
//
//   cc_test(
//       name = "scenario_fuzz_replay_test",
//       args = ["collision/fuzz/corpus/scenario", "data/scenarios"],
//       data = glob(["fuzz/corpus/scenario/*"]) + ["//data:scenarios"],
//       deps = [":scenario_fuzz_target", "//fuzz:replay_test_main"],
//   )
//
// The arguments are corpus directories relative to the workspace root (the
// test's working directory). Names carry meaning: a file whose name starts
// with "valid" must be accepted, one starting with "bad" must be refused
// (any other name, e.g. a fuzzer-found input, may be either). Every
// directory must be non-empty, and the corpus as a whole must hold at least
// one accepted and one refused input, so a parser that starts refusing
// everything (or nothing) fails the test.
#ifndef KINOPLAN_FUZZ_REPLAY_H_
#define KINOPLAN_FUZZ_REPLAY_H_

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

#endif  // KINOPLAN_FUZZ_REPLAY_H_
