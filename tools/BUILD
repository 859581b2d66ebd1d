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

# --- train, eval_controller (learning): the car's learned PFF models.
cc_binary(
    name = "train",
    srcs = ["train.cc"],
    deps = [
        "//learning:car_model",
        "//learning:dataset",
        "//learning:mlp",
        "//learning:trainer",
        "//third_party:absl_flags",
        "//third_party:absl_status",
        "//third_party:absl_strings",
        "//third_party:json",
    ],
)

cc_binary(
    name = "eval_controller",
    srcs = ["eval_controller.cc"],
    deps = [
        "//dynamics:kinematic_car",
        "//dynamics:running_cost",
        "//learning:car_model",
        "//steering:ipopt_collocation",
        "//steering:learned_pff_steering",
        "//third_party:absl_flags",
        "//third_party:absl_strings",
        "//third_party:json",
    ],
)

# --- gen_dataset, merge_dataset (ipopt): the car's optimal-trajectory data set.
cc_binary(
    name = "gen_dataset",
    srcs = ["gen_dataset.cc"],
    deps = [
        "//dynamics:kinematic_car",
        "//dynamics:running_cost",
        "//learning:dataset",
        "//steering:ipopt_collocation",
        "//third_party:absl_flags",
        "//third_party:absl_status",
        "//third_party:absl_strings",
        "//third_party:eigen",
        "//third_party:json",
    ],
)

cc_binary(
    name = "merge_dataset",
    srcs = ["merge_dataset.cc"],
    deps = [
        "//learning:dataset",
        "//third_party:absl_flags",
        "//third_party:absl_status",
        "//third_party:json",
    ],
)

sh_test(
    name = "gen_dataset_test",
    srcs = ["gen_dataset_test.sh"],
    args = [
        "$(rootpath :gen_dataset)",
        "$(rootpath :merge_dataset)",
    ],
    data = [
        ":gen_dataset",
        ":merge_dataset",
    ],
)

sh_test(
    name = "train_eval_test",
    srcs = ["train_eval_test.sh"],
    args = [
        "$(rootpath :gen_dataset)",
        "$(rootpath :train)",
        "$(rootpath :eval_controller)",
    ],
    data = [
        ":eval_controller",
        ":gen_dataset",
        ":train",
    ],
)
