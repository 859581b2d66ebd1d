package(default_visibility = ["//visibility:public"])

# --- dataset (owner: ipopt): optimal-trajectory data sets, file format and reader.
cc_library(
    name = "dataset",
    srcs = ["dataset.cc"],
    hdrs = ["dataset.h"],
    deps = [
        "//base:atomic_file",
        "//base:check",
        "//third_party:absl_status",
        "//third_party:absl_strings",
        "//third_party:eigen",
    ],
)

cc_test(
    name = "dataset_test",
    srcs = ["dataset_test.cc"],
    deps = [
        ":dataset",
        "//base:atomic_file",
        "//third_party:absl_strings",
        "//third_party:gtest_main",
    ],
)

# --- mlp, mlp_io, trainer (owner: learning): the networks of the learned steering.
cc_library(
    name = "mlp",
    srcs = ["mlp.cc"],
    hdrs = ["mlp.h"],
    deps = [
        "//base:check",
        "//third_party:absl_status",
        "//third_party:absl_strings",
        "//third_party:eigen",
    ],
)

cc_library(
    name = "mlp_io",
    srcs = ["mlp_io.cc"],
    hdrs = ["mlp_io.h"],
    deps = [
        ":mlp",
        "//base:atomic_file",
        "//third_party:absl_status",
        "//third_party:absl_strings",
    ],
)

cc_library(
    name = "trainer",
    srcs = ["trainer.cc"],
    hdrs = ["trainer.h"],
    deps = [
        ":mlp",
        "//base:check",
        "//third_party:absl_status",
        "//third_party:absl_strings",
        "//third_party:eigen",
    ],
)

cc_test(
    name = "mlp_test",
    srcs = ["mlp_test.cc"],
    deps = [
        ":mlp",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "mlp_io_test",
    srcs = ["mlp_io_test.cc"],
    deps = [
        ":dataset",
        ":mlp_io",
        "//base:atomic_file",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "trainer_test",
    srcs = ["trainer_test.cc"],
    deps = [
        ":trainer",
        "//third_party:gtest_main",
    ],
)

# The kinematic car's learned PFF models: features and model directory.
cc_library(
    name = "car_model",
    srcs = ["car_model.cc"],
    hdrs = ["car_model.h"],
    deps = [
        ":mlp",
        ":mlp_io",
        "//third_party:absl_status",
        "//third_party:absl_strings",
        "//third_party:eigen",
        "//third_party:json",
    ],
)

cc_binary(
    name = "mlp_benchmark",
    srcs = ["mlp_benchmark.cc"],
    data = ["//models:car"],
    deps = [
        ":car_model",
        ":mlp",
        ":trainer",
        "//dynamics:kinematic_car",
        "//steering:learned_pff_steering",
        "//third_party:benchmark_main",
        "//third_party:eigen",
    ],
)

sh_test(
    name = "mlp_benchmark_smoke_test",
    srcs = ["benchmark_smoke_test.sh"],
    args = ["$(location :mlp_benchmark)"],
    data = [":mlp_benchmark"],
)

cc_test(
    name = "car_model_test",
    srcs = ["car_model_test.cc"],
    deps = [
        ":car_model",
        ":mlp_io",
        "//third_party:gtest_main",
    ],
)

# --- Fuzzing (issue 10; fuzz/harness.h): the model-file and data-set readers.
# `tools/dev.sh fuzz` runs the libFuzzer binaries (clang, --config=fuzz); the
# replay tests run every corpus file with gcc in `bazel test //...`. The
# binaries need --config=fuzz (no main() otherwise), hence manual.
cc_library(
    name = "mlp_fuzz_target",
    testonly = True,
    srcs = ["fuzz/mlp_fuzzer.cc"],
    deps = [
        ":car_model",
        ":dataset",
        ":mlp",
        ":mlp_io",
        "//fuzz:harness",
        "//third_party:absl_strings",
        "//third_party:eigen",
    ],
    alwayslink = True,
)

cc_binary(
    name = "mlp_fuzzer",
    testonly = True,
    tags = ["manual"],
    deps = [":mlp_fuzz_target"],
)

cc_test(
    name = "mlp_fuzz_replay_test",
    size = "small",
    args = ["learning/fuzz/corpus/mlp"],
    data = glob(["fuzz/corpus/mlp/*"]),
    deps = [
        ":mlp_fuzz_target",
        "//fuzz:replay_test_main",
    ],
)

cc_library(
    name = "dataset_fuzz_target",
    testonly = True,
    srcs = ["fuzz/dataset_fuzzer.cc"],
    deps = [
        ":dataset",
        "//fuzz:harness",
        "//third_party:absl_strings",
    ],
    alwayslink = True,
)

cc_binary(
    name = "dataset_fuzzer",
    testonly = True,
    tags = ["manual"],
    deps = [":dataset_fuzz_target"],
)

cc_test(
    name = "dataset_fuzz_replay_test",
    size = "small",
    args = ["learning/fuzz/corpus/dataset"],
    data = glob(["fuzz/corpus/dataset/*"]),
    deps = [
        ":dataset_fuzz_target",
        "//fuzz:replay_test_main",
    ],
)

# Writes the seed corpora above with the real writers (valid files and
# near-misses): bazel run //learning:make_fuzz_seeds -- $PWD/learning/fuzz/corpus
cc_binary(
    name = "make_fuzz_seeds",
    srcs = ["fuzz/make_seeds.cc"],
    deps = [
        ":car_model",
        ":dataset",
        ":mlp",
        ":mlp_io",
        "//base:atomic_file",
        "//third_party:eigen",
    ],
)

cc_library(
    name = "car_feature_set_fuzz_target",
    testonly = True,
    srcs = ["fuzz/car_feature_set_fuzzer.cc"],
    deps = [
        ":car_model",
        "//fuzz:harness",
        "//third_party:absl_strings",
    ],
    alwayslink = True,
)

cc_binary(
    name = "car_feature_set_fuzzer",
    testonly = True,
    tags = ["manual"],
    deps = [":car_feature_set_fuzz_target"],
)

cc_test(
    name = "car_feature_set_fuzz_replay_test",
    size = "small",
    args = ["learning/fuzz/corpus/car_feature_set"],
    data = glob(["fuzz/corpus/car_feature_set/*"]),
    deps = [
        ":car_feature_set_fuzz_target",
        "//fuzz:replay_test_main",
    ],
)
