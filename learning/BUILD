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
