# Shipped data: the scenario files and their format (data/scenarios/FORMAT.md).
package(default_visibility = ["//visibility:public"])

filegroup(
    name = "scenarios",
    srcs = glob(["scenarios/*.json"]),
)
