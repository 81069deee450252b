#!/usr/bin/env bash
# Monitors across a restart: the demo bed (DEM) and the sedimenting
# suspension (FVM-DEM) run to 2T in one go, and to T plus a restart to 2T.
# The restarted run's results.monitors (last values, time means, sample
# counts) equal the uninterrupted run's, its monitor files hold the rows after
# the restart only, and the state digests agree.
set -u
laden=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
report() { echo "FAIL $1"; failures=$((failures + 1)); }

cat "$source_dir/cases/demo/settling_bed.toml" - > "$work/bed.toml" <<'CASE'

[[monitors]]
name = "bed"
kind = "solids"
interval = 0.005
fraction = 0.9

[[monitors]]
name = "energy"
kind = "energy"
interval = 0.01
mean_from = 0.02
CASE

check() {  # name, case, T, 2T, extra args...
  local name=$1 case=$2 half=$3 whole=$4
  shift 4
  "$laden" run "$case" --out "$work/$name.whole" --set case.end_time=$whole --set case.checkpoint_interval=$half "$@" \
    > /dev/null 2>&1 || { report "$name: the whole run failed"; return; }
  "$laden" run "$case" --out "$work/$name.half" --set case.end_time=$half --set case.checkpoint_interval=$half "$@" \
    > /dev/null 2>&1 || { report "$name: the first half failed"; return; }
  "$laden" run "$case" --out "$work/$name.rest" --set case.end_time=$whole --set case.checkpoint_interval=$half "$@" \
    --restart "$work/$name.half/checkpoint.bin" > "$work/$name.rest.txt" 2>&1 ||
    { report "$name: the restart failed: $(tail -2 "$work/$name.rest.txt")"; return; }
  python3 - "$work/$name.whole" "$work/$name.rest" "$half" <<'PY' || failures=$((failures + 1))
import csv, json, os, sys
whole, rest, half = sys.argv[1], sys.argv[2], float(sys.argv[3])
a = json.load(open(os.path.join(whole, "summary.json")))
b = json.load(open(os.path.join(rest, "summary.json")))
bad = []
if a["state_digest"] != b["state_digest"]:
    bad.append(f"state digests {a['state_digest']} and {b['state_digest']}")
if a["results"]["monitors"] != b["results"]["monitors"]:
    bad.append("results.monitors differ")
for name in a["results"]["monitors"]:
    rows = list(csv.reader(open(os.path.join(rest, "monitors", name + ".csv"))))[1:]
    if not rows or float(rows[0][0]) <= half:
        bad.append(f"{name}.csv of the restarted run starts at {rows[0][0] if rows else 'nothing'}, expected after {half}")
for b_ in bad:
    print("FAIL", os.path.basename(whole), b_)
if not bad:
    print("ok  ", os.path.basename(whole), "monitors and digest equal after the restart;",
          ", ".join(f"{k}: {v['samples']} samples" for k, v in a["results"]["monitors"].items()))
sys.exit(1 if bad else 0)
PY
}

check bed "$work/bed.toml" 0.04 0.08
check suspension "$source_dir/cases/examples/sedimenting_suspension.toml" 0.1 0.2
[ $failures -eq 0 ]
