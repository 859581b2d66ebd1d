cc_binary(
    name = "drive",
    srcs = ["drive.cc"],
    deps = [
        "@kinoplan//dynamics:integrator",
        "@kinoplan//dynamics:kinematic_car",
    ],
)
