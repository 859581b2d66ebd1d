# Shipped data: copies of ../shared/scenarios (the format is a contract; the
# copies are byte-identical, see data/scenarios/FORMAT.md).
package(default_visibility = ["//visibility:public"])

filegroup(
    name = "scenarios",
    srcs = glob(["scenarios/*.json"]),
)
