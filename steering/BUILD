# steering/: how to connect two states optimally.
package(default_visibility = ["//visibility:public"])

# The interface planners see.
cc_library(
    name = "steering",
    hdrs = ["steering.h"],
    deps = [
        "//base:check",
        "//dynamics:running_cost",
        "//dynamics:system",
        "//dynamics:trajectory",
        "//third_party:eigen",
    ],
)
