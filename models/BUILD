# Shipped learned models (produced by //tools:gen_dataset, //tools:train;
# the regeneration commands are in the README).
package(default_visibility = ["//visibility:public"])

# The kinematic car's PFF controller and cost-to-go (learning/car_model.h).
filegroup(
    name = "car",
    srcs = [
        "car/controller.kpnn",
        "car/cost_to_go.kpnn",
    ],
)
