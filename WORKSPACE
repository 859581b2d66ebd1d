workspace(name = "kinoplan")

# Fully offline: Bazel 4.2.3 from Debian, system libraries from Debian, and
# in-tree stand-ins for the repositories Bazel would otherwise download.
# See docs/building-offline.md.

local_repository(
    name = "rules_cc",
    path = "third_party/bazel/rules_cc",
)

local_repository(
    name = "rules_java",
    path = "third_party/bazel/rules_java",
)

local_repository(
    name = "remote_coverage_tools",
    path = "third_party/bazel/remote_coverage_tools",
)

# Eigen is header-only; its headers live in /usr/include/eigen3 and are
# included as <Eigen/Dense>.
new_local_repository(
    name = "eigen",
    build_file = "//third_party:eigen.BUILD",
    path = "/usr/include/eigen3",
)

# OMPL (libompl-dev, 1.5.2): its headers live in /usr/include/ompl-1.5 and are
# included as <ompl/...>. Only //planning/ompl (the OMPL bridge) and the
# tools built on it depend on it.
new_local_repository(
    name = "ompl",
    build_file = "//third_party:ompl.BUILD",
    path = "/usr/include/ompl-1.5",
)

# The system Python's headers (python3-dev) for the extension module //python:kinoplan.so;
# pybind11's headers (pybind11-dev) are in /usr/include.
load("//third_party:python.bzl", "python_headers")

python_headers(name = "python_headers")
