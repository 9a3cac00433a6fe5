#!/usr/bin/env bash
# The built-in page in a real browser: headless Chromium (puppeteer-core)
# loads http://127.0.0.1:PORT/ from the running sim demo, the screenshots'
# pixels show the costmap, the plan and the robot moving, and a click sends
# a goal the navigator drives to (page_check.mjs). The last screenshot is
# kept in OUT_DIR (docs/live_view.png when run by hand with that argument).
# Skipped (77) without node, the packages or chromium.
set -u
alphanav="$(realpath "$1")"
out_dir="${2:-}"
. "$(dirname "${BASH_SOURCE[0]}")/npm_env.sh"
need_npm puppeteer-core
export CHROMIUM="${CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}"
[ -n "$CHROMIUM" ] || { echo "skipped: chromium is not installed (scripts/install-deps.sh installs it)"; exit 77; }
work="$(mktemp -d)"
. "$here/live_sim.sh"
shots="${out_dir:-$work/shots}"
mkdir -p "$shots"
node "$here/page_check.mjs" "http://127.0.0.1:$live_port/" "$shots" --timeout-s 120
rc=$?
grep -E "new goal from goal_pose" "$live_log" | tail -2
alive "$live_pid" && echo "ok: the sim demo still runs" || { echo "FAIL: the sim demo died:"; tail -30 "$live_log"; rc=1; }
[ $rc -eq 0 ] || { echo "--- sim demo log (tail)"; tail -40 "$live_log"; }
exit $rc
