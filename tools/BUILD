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

# --- plan, fmt_pff, fmt_star, kino_rrt_star, compare (planning): planners on
# scenario files; result.json, plan.svg, compare.csv/svg.
cc_library(
    name = "svg",
    srcs = ["svg.cc"],
    hdrs = ["svg.h"],
    deps = [
        "//collision:scenario",
        "//dynamics:system",
        "//planning:planner",
        "//third_party:absl_strings",
    ],
)

cc_library(
    name = "flag_check",
    srcs = ["flag_check.cc"],
    hdrs = ["flag_check.h"],
    deps = ["//third_party:absl_flags"],
)

cc_library(
    name = "plan_lib",
    srcs = ["plan_lib.cc"],
    hdrs = ["plan_lib.h"],
    data = ["//models:car"],  # the default of --model_dir (MakeToolSetup)
    deps = [
        "//collision:scenario",
        "//learning:car_model",
        "//planning:fmt_pff",
        "//planning:planner",
        "//planning:planner_registry",
        "//planning:refine",
        "//planning:setup",
        "//third_party:absl_status",
        "//third_party:absl_strings",
        "//third_party:json",
    ],
)

cc_library(
    name = "plan_main",
    srcs = ["plan_main.cc"],
    hdrs = ["plan_main.h"],
    deps = [
        ":flag_check",
        ":plan_lib",
        ":svg",
        "//base:atomic_file",
        "//collision:scenario",
        "//planning:planner_registry",
        "//planning:solution_check",
        "//third_party:absl_flags",
        "//third_party:absl_strings",
    ],
)

[cc_binary(
    name = name,
    srcs = [name + ".cc"],
    deps = [":plan_main"],
) for name in [
    "plan",
    "fmt_pff",
    "fmt_star",
    "kino_rrt_star",
]]

cc_binary(
    name = "compare",
    srcs = ["compare.cc"],
    deps = [
        ":flag_check",
        ":plan_lib",
        ":svg",
        "//base:atomic_file",
        "//collision:scenario",
        "//planning:planner_registry",
        "//planning:refine",
        "//planning:solution_check",
        "//third_party:absl_flags",
        "//third_party:absl_strings",
    ],
)

sh_test(
    name = "plan_test",
    size = "medium",
    srcs = ["plan_test.sh"],
    args = [
        "$(rootpath :plan)",
        "$(rootpath :fmt_pff)",
        "$(rootpath :fmt_star)",
        "$(rootpath :kino_rrt_star)",
        "$(rootpath :compare)",
        "$(rootpath //data:scenarios/di_forest.json)",
        "$(rootpath //data:scenarios/di_walls.json)",
        "$(rootpath //planning:testdata/di_enclosed.json)",
    ],
    data = [
        ":compare",
        ":fmt_pff",
        ":fmt_star",
        ":kino_rrt_star",
        ":plan",
        "//data:scenarios/di_forest.json",
        "//data:scenarios/di_walls.json",
        "//planning:testdata/di_enclosed.json",
    ],
)

# --- random_envs (randenv): one planner on many seeded random environments;
# envs.csv, summary.json, scenarios/, random_envs.svg, one JSON line.
cc_binary(
    name = "random_envs",
    srcs = ["random_envs.cc"],
    deps = [
        ":flag_check",
        ":plan_lib",
        ":svg",
        "//base:atomic_file",
        "//collision:random_scenario",
        "//collision:scenario",
        "//planning:planner_registry",
        "//planning:solution_check",
        "//third_party:absl_flags",
        "//third_party:absl_strings",
        "//third_party:json",
    ],
)

sh_test(
    name = "random_envs_test",
    size = "small",
    srcs = ["random_envs_test.sh"],
    args = [
        "$(rootpath :random_envs)",
        "$(rootpath :plan)",
    ],
    data = [
        ":plan",
        ":random_envs",
    ],
)

# --- plan_car_test (learning): the car through //tools:plan with the shipped models.
sh_test(
    name = "plan_car_test",
    size = "medium",
    srcs = ["plan_car_test.sh"],
    args = [
        "$(rootpath :plan)",
        "$(rootpath //data:scenarios/car_forest.json)",
        "$(rootpath //data:scenarios/car_walls.json)",
    ],
    data = [
        ":plan",
        "//data:scenarios/car_forest.json",
        "//data:scenarios/car_walls.json",
    ],
)
