# The OMPL bridge (issue 12): OMPL's control-based SST, RRT and KPIECE1
# planning kinoplan's problems, and their planner registry entries. Nothing
# in the core depends on this package; the tools compose its entries with
# the core's (tools/plan_lib.h ToolPlanners()).
package(default_visibility = ["//visibility:public"])

cc_library(
    name = "ompl_planner",
    srcs = ["ompl_planner.cc"],
    hdrs = ["ompl_planner.h"],
    deps = [
        "//base:check",
        "//dynamics:integrator",
        "//dynamics:trajectory",
        "//planning:edge_checker",
        "//planning:planner",
        "//planning:problem",
        "//third_party:absl_status",
        "//third_party:absl_strings",
        "//third_party:eigen",
        "//third_party:ompl",
    ],
)

cc_library(
    name = "ompl_planners",
    srcs = ["ompl_planners.cc"],
    hdrs = ["ompl_planners.h"],
    deps = [
        ":ompl_planner",
        "//planning:planner_registry",
    ],
)

cc_test(
    name = "ompl_planner_test",
    size = "medium",
    srcs = ["ompl_planner_test.cc"],
    data = [
        "//data:scenarios",
        "//models:car",
    ],
    shard_count = 2,
    deps = [
        ":ompl_planner",
        ":ompl_planners",
        "//learning:car_model",
        "//planning:planner_registry",
        "//planning:planner_testing",
        "//planning:setup",
        "//planning:solution_check",
        "//third_party:gtest_main",
    ],
)
