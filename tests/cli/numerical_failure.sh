#!/usr/bin/env bash
# A run that fails numerically (here: a sphere falls out through an open floor)
# exits with code 3, says what failed, writes a summary with status "failed",
# the reason, the exit code and no results, and keeps its last good
# checkpoint, which restarts and fails again at the same time and step. A run
# that fails before its first checkpoint interval keeps the checkpoint of its
# start.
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
json() {  # file, key: the value of a top-level key of summary.json
  python3 -c 'import json,sys; v=json.load(open(sys.argv[1])).get(sys.argv[2]); print(json.dumps(v))' "$1" "$2"
}
fail() { echo "FAIL $1"; echo "$msg"; exit 1; }

msg=$("$laden" run "$work/leak.toml" --out "$work/out" 2>&1)
rc=$?
first_msg=$msg
[ $rc -eq 3 ] || fail "exit code $rc, expected 3"
grep -qi "left the domain\|leaving the domain\|outside the domain" <<< "$msg" || fail "message does not say the sphere left the domain"
[ -f "$work/out/checkpoint.bin" ] || fail "no checkpoint left"
summary="$work/out/summary.json"
[ "$(json "$summary" status)" = '"failed"' ] || fail "summary does not say failed"
grep -q "left the domain" <<< "$(json "$summary" reason)" || fail "summary has no reason: $(json "$summary" reason)"
[ "$(json "$summary" exit_code)" = 3 ] || fail "summary exit_code $(json "$summary" exit_code), expected 3"
[ "$(json "$summary" results)" = '{}' ] || fail "a failed run reports results"
[ "$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["checkpoint"]["time"])' "$summary")" = 0.05 ] ||
  fail "the last good checkpoint is not the one of t = 0.05 s: $(json "$summary" checkpoint)"
# The last good checkpoint is from before the failure and restarts; the run
# is deterministic, so it fails again where it failed.
"$laden" run "$work/leak.toml" --out "$work/again" --restart "$work/out/checkpoint.bin" > "$work/again.txt" 2>&1
rc2=$?
[ $rc2 -eq 3 ] || fail "restart from the last good checkpoint gave exit code $rc2, expected to fail again with 3"
grep -q "restarted from" "$work/again/log.txt" || fail "restart did not load the checkpoint"
[ "$(json "$work/again/summary.json" steps)" = "$(json "$summary" steps)" ] ||
  fail "the restart failed at step $(json "$work/again/summary.json" steps), the run at $(json "$summary" steps)"

# Failing before the first checkpoint interval: the checkpoint of the start.
msg=$("$laden" run "$work/leak.toml" --out "$work/early" --set case.checkpoint_interval=0.4 2>&1)
rc=$?
[ $rc -eq 3 ] || fail "early failure: exit code $rc, expected 3"
[ "$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["checkpoint"]["time"])' "$work/early/summary.json")" = 0.0 ] ||
  fail "early failure: no checkpoint of the start: $(json "$work/early/summary.json" checkpoint)"
"$laden" run "$work/leak.toml" --out "$work/early_again" --restart "$work/early/checkpoint.bin" \
  --set case.checkpoint_interval=0.4 > "$work/early_again.txt" 2>&1
rc3=$?
[ $rc3 -eq 3 ] || fail "restart from the start checkpoint gave exit code $rc3, expected 3"
# (Another checkpoint interval lands other steps on checkpoint times: compare with the early run.)
[ "$(json "$work/early_again/summary.json" steps)" = "$(json "$work/early/summary.json" steps)" ] ||
  fail "restart from the start failed at another step"
echo "ok   exit code 3, summary with reason, restart fails again at step $(json "$summary" steps): $(grep -i domain <<< "$first_msg" | head -1)"
