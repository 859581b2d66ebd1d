package(default_visibility = ["//visibility:public"])

# Always-on invariant checks (KINOPLAN_CHECK). Depends on nothing.
cc_library(
    name = "check",
    hdrs = ["check.h"],
)

# Golden-section minimisation of a unimodal function (header only).
cc_library(
    name = "golden_section",
    hdrs = ["golden_section.h"],
)

# Writes a file atomically: a temporary beside it, then rename.
cc_library(
    name = "atomic_file",
    srcs = ["atomic_file.cc"],
    hdrs = ["atomic_file.h"],
    deps = [
        "//third_party:absl_status",
        "//third_party:absl_strings",
    ],
)

cc_test(
    name = "atomic_file_test",
    srcs = ["atomic_file_test.cc"],
    deps = [
        ":atomic_file",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "golden_section_test",
    srcs = ["golden_section_test.cc"],
    deps = [
        ":golden_section",
        "//third_party:gtest_main",
    ],
)

# Malloc settings for the Ipopt benchmarks (keeps MUMPS's blocks; see the file).
cc_library(
    name = "benchmark_malloc",
    srcs = ["benchmark_malloc.cc"],
    alwayslink = True,
)
