# Sourced by the e2e scripts: the CLI given as $1, this folder, localhost-only
# discovery, a scratch folder as the working directory, and cleanup of the
# processes in $world and $planner (kill -9) and of the scratch folder at exit;
# and wait_for / log_has / log_count / alive (../lib/wait.sh) to wait with deadlines.
source "$(dirname "${BASH_SOURCE[0]}")/../lib/wait.sh"
alphanav="$(realpath "$1")"
dir="$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
work="$(mktemp -d)"
world="" planner=""
trap 'kill -9 $planner $world 2>/dev/null; rm -rf "$work"' EXIT
cd "$work"
