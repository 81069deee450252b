#!/usr/bin/env bash
# A run that fails numerically (here: a sphere falls out through an open floor)
# exits with code 3, says what failed, keeps its last good checkpoint, which
# restarts, and writes a summary with status "failed" and no results.
set -u
laden=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/leak.toml" <<'CASE'
[case]
name = "leak"
end_time = 0.5
checkpoint_interval = 0.05
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.05, 0.05, 0.05]
[[walls]]
face = "zlo"
fluid = "open"
[fluid]
method = "none"
[solids]
diameter = 0.004
density = 1200.0
[dem]
kn = 2000.0
[[solids.spheres]]
position = [0.025, 0.025, 0.02]
CASE
msg=$("$laden" run "$work/leak.toml" --out "$work/out" 2>&1)
rc=$?
fail() { echo "FAIL $1"; echo "$msg"; exit 1; }
[ $rc -eq 3 ] || fail "exit code $rc, expected 3"
grep -qi "left the domain\|leaving the domain\|outside the domain" <<< "$msg" || fail "message does not say the sphere left the domain"
[ -f "$work/out/checkpoint.bin" ] || fail "no checkpoint left"
grep -q '"status": "failed"' "$work/out/summary.json" || fail "summary does not say failed"
grep -q '"results": {}' "$work/out/summary.json" || fail "a failed run reports results"
# The last good checkpoint is from before the failure and restarts.
"$laden" run "$work/leak.toml" --out "$work/again" --restart "$work/out/checkpoint.bin" > "$work/again.txt" 2>&1
rc2=$?
[ $rc2 -eq 3 ] || fail "restart from the last good checkpoint gave exit code $rc2, expected to fail again with 3"
grep -q "restarted from" "$work/again/log.txt" || fail "restart did not load the checkpoint"
echo "ok   exit code 3, message: $(grep -i domain <<< "$msg" | head -1)"
