#!/usr/bin/env bash
# coupling.analysis.end_at_clearance ends a single-particle run when the
# sphere reaches the bottom clearance: the run stops early, completed, with
# the same terminal velocity and averaging window as the run to end_time
# (the window ends at the clearance either way). DEM-FVM, d = 8 mm, one-way.
set -u
laden=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for flag in false true; do
  "$laden" run "$source_dir/cases/paper/single_particle.toml" --out "$work/$flag" --threads 1 \
    --set fluid.method=fvm --set solids.diameter=0.008 --set coupling.mode=one-way \
    --set coupling.analysis.end_at_clearance=$flag > "$work/$flag.log" 2>&1 || { echo "FAIL run $flag"; cat "$work/$flag.log"; exit 1; }
done
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
full, early = (json.load(open(f"{work}/{f}/summary.json")) for f in ("false", "true"))
ok = True
def check(what, cond):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
check(f"both completed ({full['status']}, {early['status']})", full["status"] == early["status"] == "completed")
check(f"the early run ends at {early['time']:.4g} s, before the other's {full['time']:.4g} s",
      early["time"] < 0.75 * full["time"])
check("the early run reached the clearance", early["results"]["reached_clearance"] is True)
for key in ("terminal_velocity", "window"):
    check(f"{key} the same: {full['results'][key]} and {early['results'][key]}", full["results"][key] == early["results"][key])
sys.exit(0 if ok else 1)
PY
