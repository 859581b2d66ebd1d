package(default_visibility = ["//visibility:public"])

# Always-on invariant checks (KINOPLAN_CHECK). Depends on nothing.
cc_library(
    name = "check",
    hdrs = ["check.h"],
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
