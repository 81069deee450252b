#!/usr/bin/env bash
# A checkpoint that is truncated, corrupted (checksum mismatch), of another
# format version or of another case (its identity: a key other than the
# run-control ones differs, here fluid.viscosity) is refused with exit code 2,
# a message that says which of the four it is, and no output written. The
# intact checkpoint restarts, also to a later end time.
set -u
laden=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cat > "$work/bed.toml" <<'CASE'
[case]
name = "bed"
end_time = 0.02
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.02, 0.02, 0.04]
[solids]
diameter = 0.004
density = 1200.0
[dem]
kn = 2000.0
[[solids.blocks]]
origin = [0.004, 0.004, 0.004]
counts = [3, 3, 4]
spacing = 0.0045
CASE
"$laden" run "$work/bed.toml" --out "$work/first" > "$work/first.txt" 2>&1 || { echo "FAIL the first run failed"; cat "$work/first.txt"; exit 1; }
good="$work/first/checkpoint.bin"
size=$(stat -c %s "$good")

expect_refused() {  # description, checkpoint, expected message fragment, extra args...
  local what=$1 file=$2 fragment=$3
  shift 3
  local out="$work/out_$RANDOM"
  local msg
  msg=$("$laden" run "$work/bed.toml" --out "$out" --restart "$file" "$@" 2>&1)
  local rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL $what: exit code $rc, expected 2 ($msg)"; failures=$((failures + 1)); return; fi
  if ! grep -qF -- "$fragment" <<< "$msg"; then echo "FAIL $what: message '$msg' lacks '$fragment'"; failures=$((failures + 1)); return; fi
  if [ -e "$out" ]; then echo "FAIL $what: output was written"; failures=$((failures + 1)); return; fi
  echo "ok   $what: $msg"
}

head -c $((size / 2)) "$good" > "$work/truncated.bin"
expect_refused "truncated" "$work/truncated.bin" "truncated"

cp "$good" "$work/corrupted.bin"
at=$((size / 2))
byte=$(od -An -tu1 -j $at -N1 "$good" | tr -d ' ')
printf "$(printf '\\%03o' $(( (byte + 1) % 256 )))" | dd of="$work/corrupted.bin" bs=1 seek=$at conv=notrunc status=none
cmp -s "$good" "$work/corrupted.bin" && { echo "FAIL the corrupted copy equals the original"; failures=$((failures + 1)); }
expect_refused "corrupted" "$work/corrupted.bin" "checksum mismatch"

cp "$good" "$work/version.bin"
printf '\x09\x00\x00\x00' | dd of="$work/version.bin" bs=1 seek=8 conv=notrunc status=none  # the u32 after the magic
expect_refused "another format version" "$work/version.bin" "format version 9"

expect_refused "another case" "$good" "fluid.viscosity (0.001 in the checkpoint, 0.002 now)" --set fluid.viscosity=0.002

# The intact checkpoint restarts, with a later end time (a run-control key).
msg=$("$laden" run "$work/bed.toml" --out "$work/resumed" --restart "$good" --set case.end_time=0.03 2>&1)
rc=$?
if [ $rc -ne 0 ] || ! grep -q "restarted from" "$work/resumed/log.txt"; then
  echo "FAIL the intact checkpoint did not restart (exit $rc): $msg"; failures=$((failures + 1))
else
  echo "ok   the intact checkpoint restarts to a later end time"
fi
[ $failures -eq 0 ]
