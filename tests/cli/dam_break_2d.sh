#!/usr/bin/env bash
# The 2D dam break (cases/sph/dam_break_2d.toml) at a coarse resolution,
# dx = L/20, with the fixed wall particles of Adami et al. 2012: it runs
# through the first impact on the far wall (to t sqrt(2g/L) = 4.5) with no
# guard trip, and its surge front is within 15% rms of Martin & Moyce's
# (1952) experiment for t sqrt(2g/L) <= 3 (tools/dam_break_front.py holds the
# digitised data and its citation). The paper's ghost walls run the same
# case too; whether they trip the guard is only reported. A restart from
# half-way reproduces the state digest.
set -u
laden=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
case_file="$source_dir/cases/sph/dam_break_2d.toml"
coarse=(--set sph.spacing=0.00825 --set sph.smoothing_length=0.010725 --set case.end_time=0.4127
        --set case.output_interval=0.0 --set case.checkpoint_interval=0.2)
digest() { grep -o '"state_digest": *"[^"]*"' "$1/summary.json"; }

if "$laden" run "$case_file" --out "$work/adami" "${coarse[@]}" > "$work/adami.log" 2>&1; then
  echo "ok   adami: ran through the impact to t sqrt(2g/L) = 4.5 with no guard trip"
else
  echo "FAIL adami: the dam break stopped: $(tail -3 "$work/adami.log")"
  exit 1
fi
if python3 "$source_dir/tools/dam_break_front.py" "$work/adami" --t-max 3 --tolerance 0.15 > "$work/front.txt"; then
  echo "ok   $(tail -1 "$work/front.txt")"
else
  echo "FAIL front against Martin & Moyce:"; cat "$work/front.txt"; failures=$((failures + 1))
fi
if [ ! -f "$work/adami/fluid.pvd" ]; then echo "FAIL no VTK frames (fluid.pvd)"; failures=$((failures + 1)); fi

# A restart from t = 0.2 s (the wall particles are rebuilt from the
# geometry) ends with the digest of the run never stopped.
"$laden" run "$case_file" --out "$work/half" "${coarse[@]}" --set case.end_time=0.2 > "$work/half.log" 2>&1 &&
  "$laden" run "$case_file" --out "$work/rest" "${coarse[@]}" --restart "$work/half/checkpoint.bin" > "$work/rest.log" 2>&1
if [ -n "$(digest "$work/adami")" ] && [ "$(digest "$work/adami")" = "$(digest "$work/rest" 2>/dev/null)" ]; then
  echo "ok   restart from t = 0.2 s: $(digest "$work/rest")"
else
  echo "FAIL restart: $(digest "$work/adami") against $(digest "$work/rest" 2>/dev/null) $(tail -2 "$work/rest.log")"
  failures=$((failures + 1))
fi

# An unknown wall model is bad input (exit 2) that names the models.
"$laden" check "$case_file" --set 'sph.wall.model="mdbc"' > "$work/bad.log" 2>&1
status=$?
if [ "$status" -eq 2 ] && grep -q 'sph.wall.model' "$work/bad.log" && grep -q 'adami' "$work/bad.log"; then
  echo "ok   sph.wall.model = \"mdbc\" refused with exit 2, naming the models"
else
  echo "FAIL sph.wall.model = \"mdbc\": exit $status, $(tail -2 "$work/bad.log")"; failures=$((failures + 1))
fi

# The paper's ghost walls, for the record.
if "$laden" run "$case_file" --out "$work/ghost" "${coarse[@]}" --set 'sph.wall.model="ghost"' > "$work/ghost.log" 2>&1; then
  echo "note ghost: ran to t sqrt(2g/L) = 4.5"
else
  echo "note ghost: stopped: $(grep -o 'numerical failure at t = [0-9.]* s' "$work/ghost.log" | head -1)"
fi
exit $failures
