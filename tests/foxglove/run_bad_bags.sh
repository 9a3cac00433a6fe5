#!/usr/bin/env bash
# Bad bags get clear errors that name what is wrong, and lose nothing they
# need not: no such bag, a folder without metadata.yaml or .mcap, a
# metadata.yaml naming a missing file, a file that is not MCAP, a bag cut
# short (read to its last complete chunk, "not closed"), a chunk whose CRC
# does not match (play stops, naming file and byte). And a bag with a type
# no IDL of ours has: its messages are played as the bytes they are (a
# recorder in another process gets them), a channel without a type is
# skipped with one message. Skipped (77) without node (the bag writer).
set -u
alphanav="$(realpath "$1")"
. "$(dirname "${BASH_SOURCE[0]}")/npm_env.sh"
need_npm @mcap/core
work_dir
fail=0
# expect_error WHAT PATTERN CMD...: CMD fails and says PATTERN
expect_error() {
  local what="$1" pattern="$2"; shift 2
  local out; out="$("$@" 2>&1)"; local rc=$?
  if [ $rc -ne 0 ] && grep -qE -- "$pattern" <<<"$out"; then echo "ok: $what: $(grep -E -- "$pattern" <<<"$out" | head -1)"
  else echo "FAIL: $what: exit $rc: $out"; fail=1; fi
}
expect_error "no such bag" "no such bag" "$alphanav" bag info "$work/nope"
mkdir "$work/empty"
expect_error "an empty folder" "no metadata.yaml and no .mcap" "$alphanav" bag info "$work/empty"
mkdir "$work/orphan"
printf 'rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: mcap\n  relative_file_paths:\n    - gone_0.mcap\n' >"$work/orphan/metadata.yaml"
expect_error "metadata.yaml naming a missing file" "gone_0.mcap, which is missing" "$alphanav" bag info "$work/orphan"
head -c 5000 /dev/urandom >"$work/noise.mcap"
expect_error "not MCAP" "noise.mcap: not an MCAP file" "$alphanav" bag info "$work/noise.mcap"

node "$here/mcap_write.mjs" "$work/good.mcap" --frames "$root/params/worlds/room_frames" --seconds 10 --foreign >/dev/null || exit 1
# Cut short: the complete chunks are read, and it says so.
size=$(stat -c %s "$work/good.mcap")
head -c $(( size * 2 / 3 )) "$work/good.mcap" >"$work/cut.mcap"
out="$("$alphanav" bag info "$work/cut.mcap" 2>&1)"
grep -q "Closed:            NO" <<<"$out" && grep -q "cut off" <<<"$out" &&
  echo "ok: a bag cut short: $(grep Messages <<<"$out" | tr -s ' '), not closed, the rest cut off" ||
  { echo "FAIL: bag info of a cut bag: $out"; fail=1; }
# A chunk's CRC: play stops and says where.
python3 - "$work/good.mcap" "$work/crc.mcap" <<'PY'
import struct, sys
b = bytearray(open(sys.argv[1], 'rb').read())
at = 8  # after the magic: walk the records to the first chunk
while b[at] != 0x06:
    at += 9 + struct.unpack_from('<Q', b, at + 1)[0]
length = struct.unpack_from('<Q', b, at + 1)[0]
b[at + 9 + length - 10] ^= 0xFF  # inside its (compressed) records, near their end
open(sys.argv[2], 'wb').write(bytes(b))
PY
expect_error "a damaged chunk" "crc.mcap at byte [0-9]+.*(CRC|zstd)" "$alphanav" play "$work/crc.mcap"

# A type we do not have: played as bytes; a channel without a type: skipped, said once.
"$alphanav" record -o "$work/foreign_rec" --topics /foreign --duration 8 >"$work/rec.log" 2>&1 &
rec=$!
pids+=($rec)
wait_for 30 log_has "$work/rec.log" "recording 1 topic"
"$alphanav" play "$work/good.mcap" >"$work/play.log" 2>&1
[ $? -eq 0 ] && echo "ok: the bag with a foreign type played" || { echo "FAIL: play: $(tail -5 "$work/play.log")"; fail=1; }
[ "$(grep -c '/untyped: the bag has no type for it; not played' "$work/play.log")" -eq 1 ] &&
  echo "ok: /untyped skipped, said once" || { echo "FAIL: /untyped: $(cat "$work/play.log")"; fail=1; }
wait "$rec"
out="$("$alphanav" bag info "$work/foreign_rec" 2>&1)"
n=$(grep -oE "Topic: /foreign \| Type: foo_msgs/msg/Bar \| Count: [0-9]+" <<<"$out" | grep -oE "[0-9]+$")
[ "${n:-0}" -ge 1 ] && echo "ok: /foreign (foo_msgs/msg/Bar, no IDL of ours) went over DDS as bytes: $n recorded" ||
  { echo "FAIL: /foreign not recorded: $out"; fail=1; }
exit $fail
