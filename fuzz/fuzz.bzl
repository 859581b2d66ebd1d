"""One fuzz harness (fuzz/harness.h) as three targets.

    load("//fuzz:fuzz.bzl", "kinoplan_fuzz_harness")
    kinoplan_fuzz_harness(
        name = "scenario",
        src = "fuzz/scenario_fuzzer.cc",
        deps = [":scenario"],
        corpus = "fuzz/corpus/scenario",
        seed_dirs = ["data/scenarios"],
        seed_data = ["//data:scenarios"],
    )

gives
  :scenario_fuzz_target       the harness (CheckInput, LLVMFuzzerTestOneInput)
  :scenario_fuzzer            the libFuzzer binary; needs --config=fuzz (it has no
                              main() otherwise), hence tagged manual
                              (`tools/dev.sh fuzz` builds and runs it)
  :scenario_fuzz_replay_test  gcc, in `bazel test //...`: every file of `corpus`
                              (under the package) and of `seed_dirs` (under the
                              workspace root) through the harness
"""

def kinoplan_fuzz_harness(name, src, deps, corpus, seed_dirs = [], seed_data = []):
    target = name + "_fuzz_target"
    native.cc_library(
        name = target,
        testonly = True,
        srcs = [src],
        deps = deps + ["//fuzz:harness"],
        alwayslink = True,
    )
    native.cc_binary(
        name = name + "_fuzzer",
        testonly = True,
        tags = ["manual"],
        deps = [":" + target],
    )
    native.cc_test(
        name = name + "_fuzz_replay_test",
        size = "small",
        args = [native.package_name() + "/" + corpus] + seed_dirs,
        data = native.glob([corpus + "/*"]) + seed_data,
        deps = [
            ":" + target,
            "//fuzz:replay_test_main",
        ],
    )
