# Sourced by the script tests: wait for a condition with a deadline, never for
# a fixed time (a fixed sleep passes on an idle machine and fails on a loaded one).
#
#   wait_for TIMEOUT_S CMD [ARGS...]   runs CMD every 0.1 s until it succeeds (return 0)
#                                      or TIMEOUT_S seconds passed (return 1, after a last try)
#   log_has FILE EXTENDED_REGEX        true when FILE has a line matching
#   log_count FILE EXTENDED_REGEX      how many lines of FILE match (0 when FILE is missing)
#   alive PID                          true while PID runs (a wait must stop when the process it waits on died)
wait_poll_s=0.1
wait_for() {
  local timeout_s="$1"; shift
  local deadline_ns=$(( $(date +%s%N) + ${timeout_s%.*} * 1000000000 ))
  until "$@"; do
    if [ "$(date +%s%N)" -ge "$deadline_ns" ]; then "$@"; return; fi
    sleep "$wait_poll_s"
  done
}
log_has() { [ -f "$1" ] && grep -qE -- "$2" "$1"; }
log_count() { if [ -f "$1" ]; then grep -cE -- "$2" "$1"; else echo 0; fi; }
alive() { kill -0 "$1" 2>/dev/null; }
