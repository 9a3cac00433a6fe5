#!/usr/bin/env bash
# Installs every Debian package alphanav's build, tests and demo need.
# Idempotent: does nothing when all are present. Runs as root or through sudo.
# Debian 12 (bookworm) and Ubuntu 22.04+.
set -euo pipefail

packages=(
  build-essential cmake ccache pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen   # Fast DDS 2.9 + code generator
  libssl-dev                                   # SHA-256 of the type hashes (and DDS Security)
  libeigen3-dev libyaml-cpp-dev libpng-dev     # planner core, params, PGM/PNG I/O
  libgpiod-dev                                 # AlphaBot2 motor driver (v1.6 C++ API)
  catch2                                       # unit tests (v2)
  cyclonedds-dev cyclonedds-tools              # interop tests: an independent DDS vendor
  iproute2 util-linux                          # hermetic tests: unshare -n + ip link set lo up
  fastdds-tools ethtool python3                # field tests: fast-discovery-server, veth offloads, the link
  stress-ng                                    # CPU hog: the tests must pass on a loaded machine too
  libwebsocketpp-dev libasio-dev               # the Foxglove WebSocket server (as foxglove_bridge)
  chromium                                     # the live-view page's test, in a real (headless) browser
  libzstd-dev liblz4-dev                       # MCAP bags: zstd and lz4 chunks
  libopencv-core-dev libopencv-imgproc-dev      # depth filters, run.png (not imgcodecs: it brings GDAL)
)
# Node runs the independent Foxglove clients (tests/foxglove); where a node is
# installed already (NodeSource, nvm) its npm comes with it.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The npm packages of the tests, exactly as the lock file pins them; again
# only when missing (npm ci wipes node_modules).
npm_deps() {
  local dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/foxglove"
  [ -f "$dir/package-lock.json" ] || return 0
  # npm ci writes node_modules/.package-lock.json: newer than the lock, it is that lock installed.
  if [ "$dir/node_modules/.package-lock.json" -nt "$dir/package-lock.json" ]; then
    echo "install-deps: npm packages of tests/foxglove present"
    return 0
  fi
  echo "install-deps: npm ci in tests/foxglove"
  (cd "$dir" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  npm_deps
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  sudo_cmd=()
elif command -v sudo >/dev/null 2>&1; then
  sudo_cmd=(sudo)
else
  echo "install-deps: missing packages (${missing[*]}) and not root, no sudo: install them as root" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
npm_deps
