# fuzz/: what the fuzz harnesses share: the contract (harness.h), the corpus
# replay test's main (replay.h) and kinoplan_fuzz_harness (fuzz.bzl). The
# harnesses live beside their parsers, in <package>/fuzz/ with their seed
# corpora, declared at the end of that package's BUILD. `tools/dev.sh fuzz
# [SECONDS]` builds each with clang and libFuzzer (--config=fuzz) and runs it;
# `bazel test //...` replays every corpus file with gcc.
package(default_visibility = ["//visibility:public"])

# The contract (Verdict, CheckInput, KINOPLAN_FUZZ_TARGET).
cc_library(
    name = "harness",
    srcs = ["harness.cc"],
    hdrs = ["harness.h"],
    deps = ["//third_party:absl_strings"],
)

# main() of a corpus replay test: CORPUS_DIR... as arguments.
cc_library(
    name = "replay_test_main",
    testonly = True,
    srcs = ["replay_test_main.cc"],
    hdrs = ["replay.h"],
    deps = [
        ":harness",
        "//base:atomic_file",
        "//third_party:absl_strings",
        "//third_party:gtest",
    ],
    alwayslink = True,
)
