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
