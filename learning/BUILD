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
