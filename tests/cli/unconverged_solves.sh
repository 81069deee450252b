#!/usr/bin/env bash
# A pressure solve that cannot converge (one iteration allowed) is counted, and
# after fvm.max_unconverged_solves consecutive steps the run stops with exit
# code 3, a failed summary whose reason names the equation, and a checkpoint;
# 0 only counts. The limit is a run-control key: the failed run's checkpoint
# continues with a wider one.
set -u
laden=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cat > "$work/cavity.toml" <<'CASE'
[case]
name = "cavity"
end_time = 0.05
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.1, 0.1, 0.1]
walls = "no-slip"
[[walls]]
face = "yhi"
fluid = "no-slip"
velocity = [1.0, 0.0, 0.0]
[fluid]
method = "fvm"
density = 1.0
viscosity = 0.01
gravity = [0.0, 0.0, 0.0]
[fvm]
cells = [6, 6, 6]
pressure_tolerance = 1e-12
CASE
json() {  # file, key
  python3 -c 'import json,sys; v=json.load(open(sys.argv[1])).get(sys.argv[2]); print(v if isinstance(v, (str, int)) else json.dumps(v))' "$1" "$2"
}
report() { echo "FAIL $1"; failures=$((failures + 1)); }

# Converging solves: the run completes.
"$laden" run "$work/cavity.toml" --out "$work/fine" > "$work/fine.txt" 2>&1 || report "the converging run failed: $(cat "$work/fine.txt")"
steps_fine=$(json "$work/fine/summary.json" steps)

for limit in 3 5; do
  out="$work/stuck$limit"
  msg=$("$laden" run "$work/cavity.toml" --out "$out" --set fvm.pressure_max_iterations=1 \
        --set fvm.max_unconverged_solves=$limit 2>&1)
  rc=$?
  if [ $rc -ne 3 ]; then report "limit $limit: exit code $rc, expected 3: $msg"; continue; fi
  grep -q "pressure equation did not converge in $limit consecutive steps" <<< "$msg" || report "limit $limit: message: $msg"
  [ "$(json "$out/summary.json" status)" = failed ] || report "limit $limit: summary status $(json "$out/summary.json" status)"
  grep -q "pressure equation did not converge" <<< "$(json "$out/summary.json" reason)" || report "limit $limit: summary reason"
  [ "$(json "$out/summary.json" exit_code)" = 3 ] || report "limit $limit: summary exit_code"
  [ "$(json "$out/summary.json" steps)" = $limit ] || report "limit $limit: stopped after $(json "$out/summary.json" steps) steps"
  [ -f "$out/checkpoint.bin" ] || report "limit $limit: no checkpoint"
  echo "ok   limit $limit: stopped after $(json "$out/summary.json" steps) steps (the converging run takes $steps_fine)"
done

# 0: only counted, the run completes.
"$laden" run "$work/cavity.toml" --out "$work/counted" --set fvm.pressure_max_iterations=1 \
  --set fvm.max_unconverged_solves=0 > "$work/counted.txt" 2>&1 || report "limit 0: the run did not complete: $(tail -3 "$work/counted.txt")"
[ "$(json "$work/counted/summary.json" status)" = completed ] || report "limit 0: not completed"
# Every step's pressure solve is counted: in the summary, in series.csv and as log warnings.
counted=$(json "$work/counted/summary.json" unconverged_solves)
[ "$counted" = "$(json "$work/counted/summary.json" steps)" ] || report "limit 0: $counted unconverged solves counted, expected one per step"
head -1 "$work/counted/series.csv" | grep -q ',unconverged_solves$' || report "limit 0: series.csv has no unconverged_solves column"
grep -q 'warning: step 1: .*pressure equation did not converge' "$work/counted/log.txt" || report "limit 0: no warning in log.txt"

# The checkpoint of the stopped run continues with the limit lifted.
"$laden" run "$work/cavity.toml" --out "$work/resumed" --set fvm.pressure_max_iterations=1 \
  --set fvm.max_unconverged_solves=0 --restart "$work/stuck3/checkpoint.bin" > "$work/resumed.txt" 2>&1 ||
  report "the stopped run's checkpoint did not continue: $(cat "$work/resumed.txt")"
[ $failures -eq 0 ] && echo "ok   limit 0 only counts; the stopped run's checkpoint continues with the limit lifted"
[ $failures -eq 0 ]
