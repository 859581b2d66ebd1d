#!/usr/bin/env bash
# kinoplan's one entry script.
#
#   tools/dev.sh setup   install the Debian packages the build needs (idempotent)
#   tools/dev.sh demo    setup, then plan the car through a shipped scenario
#   tools/dev.sh test    setup, then bazel test //... and build examples/consumer
#   tools/dev.sh bench   setup, then run every benchmark binary (-c opt, -march=native)
#
# Extra arguments after the command are passed to bazel (test, bench) or to
# the planner (demo).
set -euo pipefail

cd "$(dirname "$0")/.."

PACKAGES=(
  bazel-bootstrap        # Bazel 4.2.3 (+ a JDK)
  g++
  pkg-config
  libeigen3-dev
  libabsl-dev
  libgtest-dev
  libgmock-dev
  libbenchmark-dev
  coinor-libipopt-dev    # Ipopt 3.11.9 with MUMPS
  nlohmann-json3-dev
)

setup() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]})); then
    echo "dev.sh: installing ${missing[*]}" >&2
    local sudo=""
    [[ $(id -u) == 0 ]] || sudo="sudo"
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

BENCHMARKS=(
  //collision:collision_benchmark
  //steering:steer_benchmark
  //steering:ipopt_benchmark
  //learning:mlp_benchmark
  //planning:planner_benchmark
)

cmd="${1:-}"
shift || true
case "$cmd" in
  setup)
    setup
    ;;
  demo)
    setup
    mkdir -p out/demo
    if [[ -f tools/demo.sh ]]; then
      exec bash tools/demo.sh "$@"
    fi
    echo "dev.sh: no demo yet" >&2
    exit 1
    ;;
  test)
    setup
    bazel test //... "$@"
    # Another Bazel workspace that depends on @kinoplan's libraries (README).
    echo "dev.sh: building examples/consumer against @kinoplan" >&2
    (cd examples/consumer && bazel run //:drive 2>/dev/null) | grep -q "after one circle"
    echo "dev.sh: examples/consumer OK" >&2
    ;;
  bench)
    setup
    for b in "${BENCHMARKS[@]}"; do
      if bazel query "$b" >/dev/null 2>&1; then
        echo "=== $b"
        bazel run --config=bench "$b" -- "$@"
      fi
    done
    ;;
  *)
    sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
