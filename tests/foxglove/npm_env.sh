# Sourced first by the npm-client tests: the paths, the loopback-only
# discovery, and the skip (77, with why) where node or a package is missing.
#   need_npm PACKAGE   skips unless node runs and tests/foxglove/node_modules/PACKAGE exists
#   work_dir           sets $work (a fresh folder) and $pids (background processes): both cleaned up at exit
here="$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
. "$here/../lib/wait.sh"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
need_npm() {
  command -v node >/dev/null || { echo "skipped: node is not installed (scripts/install-deps.sh installs it)"; exit 77; }
  [ -d "$here/node_modules/$1" ] ||
    { echo "skipped: tests/foxglove/node_modules/$1 is missing (scripts/install-deps.sh runs npm ci)"; exit 77; }
}
work_dir() {
  work="$(mktemp -d)"
  pids=()
  trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; rm -rf "$work"' EXIT
}
