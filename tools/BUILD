# tools/: the command lines. The only package that reads flags or prints for
# people. Each tool owns one section below; keep edits inside your section.
package(default_visibility = ["//visibility:public"])

exports_files(["dev.sh"])

# --- steer (disteer): optimal DI steering between two states, one JSON line.
cc_binary(
    name = "steer",
    srcs = ["steer.cc"],
    deps = [
        "//dynamics:double_integrator",
        "//dynamics:running_cost",
        "//steering",
        "//steering:double_integrator_steering",
        "//third_party:absl_flags",
        "//third_party:absl_status",
        "//third_party:absl_strings",
        "//third_party:eigen",
        "//third_party:json",
    ],
)

sh_test(
    name = "steer_test",
    srcs = ["steer_test.sh"],
    args = ["$(rootpath :steer)"],
    data = [":steer"],
)
