#!/usr/bin/env bash
# Installs every system package mpc-builder needs (Debian 12, run as root).
# Idempotent: packages already present are skipped, apt-get runs only if something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  ccache       # used by CMake when present: repeated builds (CI, worktrees) reuse objects
  libpugixml-dev libboost-dev libxml2-utils  # CommonRoad: XML reader, polygons, xmllint for the XSD tests
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libxsimd-dev  # vector sin, cos, tan, … of the AD lanes (ocp/lane_dual.hpp)
  libgtest-dev libgmock-dev libbenchmark-dev
  coinor-libipopt-dev
  parallel jq  # sharded runs (scripts/parallel_shards.sh) and the CLI tests that compare summaries
  clang-14     # make fuzz (libFuzzer)
  nodejs chromium
  # The Python module (python/): built for and tested with Debian's /usr/bin/python3.
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm is its own package with Debian's nodejs, part of the nodejs package from other sources.
command -v npm >/dev/null 2>&1 || missing+=(npm)

if ((${#missing[@]} > 0)); then
  echo "setup: installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: missing packages and not root; install them with: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi

# Front end of the report (report/web): plotly.js and playwright-core from the npm registry, as
# pinned by package-lock.json. Skipped when node_modules was installed from this very lock file.
web="$(cd "$(dirname "$0")/.." && pwd)/report/web"
stamp="$web/node_modules/.mpcb-lock.sha256"
want="$(sha256sum "$web/package-lock.json" | cut -d' ' -f1)"
if [[ -f "$stamp" && "$(cat "$stamp")" == "$want" ]]; then
  echo "setup: report/web/node_modules up to date"
else
  echo "setup: npm ci --prefix report/web"
  npm ci --prefix "$web" --no-audit --no-fund
  echo "$want" >"$stamp"
fi
