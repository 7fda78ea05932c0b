#!/usr/bin/env bash
# Installs the Debian packages cbfstl needs to build and test. Idempotent: it asks apt only
# for what is missing, so a second run costs a dpkg query and nothing else.
set -euo pipefail

packages=(
  cmake ninja-build g++ clang-14 libclang-rt-14-dev clang-format
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcairo2-dev pkg-config ffmpeg fonts-dejavu-core
  chromium
  python3 bc  # the shell tests check JSON and timings with them
  pybind11-dev python3-dev python3-numpy python3-pytest python3-scipy python3-matplotlib
  python3-pandas python3-setuptools python3-pip python3-venv  # python/ (docs/python.md)
  slurm-wlm munge  # tests/integration/batch_slurm.test.sh starts a one-node Slurm
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm for web/ (the report's front end): Debian's, unless some node is there already
# (a nodesource node carries its own npm, and Debian's npm would conflict with it).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then missing+=(nodejs npm); fi

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The report's front end (web/): uPlot and playwright-core from npm, exactly as pinned by
# web/package-lock.json. Only when node_modules is missing or older than the lockfile.
web="$(cd "$(dirname "$0")/.." && pwd)/web"
if [ ! -d "$web/node_modules" ] || [ "$web/package-lock.json" -nt "$web/node_modules" ]; then
  echo "install-deps: npm ci --prefix web"
  npm ci --prefix "$web" --no-audit --no-fund
  touch "$web/node_modules"
fi
