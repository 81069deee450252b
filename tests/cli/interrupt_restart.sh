#!/usr/bin/env bash
# Interrupts and kills at random moments, frames and checkpoints being
# written often, so some land during those writes:
# - SIGINT / SIGTERM: the run finishes its step, writes checkpoint.bin and a
#   summary.json with status "interrupted", and exits 130 / 143; restarting
#   from that checkpoint ends in the state digest of a run never stopped;
# - SIGKILL (20 times): the folder never holds a half-written checkpoint or
#   summary: every last checkpoint restarts, to the same digest.
set -u
laden=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
case_file="$src/cases/dem/lattice_bed_4410.toml"
common=(--threads 1 --set case.end_time=0.03 --set case.output_interval=0.0015 --set case.checkpoint_interval=0.003
        --set case.progress_interval=100)

digest() { grep -o '"state_digest": "[0-9a-f]*"' "$1/summary.json" 2>/dev/null | cut -d'"' -f4; }
status() { grep -o '"status": "[a-z]*"' "$1/summary.json" 2>/dev/null | cut -d'"' -f4; }

start_ns=$(date +%s%N)
"$laden" run "$case_file" --out "$work/straight" "${common[@]}" > "$work/straight.log" 2>&1 || { echo "FAIL straight run"; cat "$work/straight.log"; exit 1; }
wall_ms=$(( ($(date +%s%N) - start_ns) / 1000000 ))
reference=$(digest "$work/straight")
[ -n "$reference" ] || { echo "FAIL: no digest in the straight run's summary"; exit 1; }
echo "straight run: ${wall_ms} ms, digest $reference"

# A moment between lo and hi times the straight run's wall time, in seconds.
random_delay() {  # lo hi
  awk -v w="$wall_ms" -v r="$RANDOM" -v lo="$1" -v hi="$2" 'BEGIN{printf "%.3f", w * (lo + (hi - lo) * r / 32767) / 1000}'
}

# Waits (up to 60 s) until the run has written its start checkpoint, so it is in
# its loop, or has ended. The load of a shared machine changes a run's speed
# from one run to the next; timing the signals from here, at most half the
# straight run's time later, keeps them inside the run.
wait_for_start() {  # run folder, pid
  local n=0
  while [ ! -f "$1/checkpoint.bin" ] && kill -0 "$2" 2>/dev/null && [ $n -lt 6000 ]; do sleep 0.01; n=$((n+1)); done
}

restart_matches() {  # run folder, label
  local from=$1 label=$2
  "$laden" run "$case_file" --out "$from.resumed" --restart "$from/checkpoint.bin" "${common[@]}" > "$from.resumed.log" 2>&1
  local rc=$? d
  d=$(digest "$from.resumed")
  if [ $rc -ne 0 ] || [ "$d" != "$reference" ]; then
    echo "FAIL $label: restart exit $rc, digest '$d', expected $reference"; tail -3 "$from.resumed.log"; failures=$((failures+1))
    return 1
  fi
  return 0
}

interrupted=0
for i in 1 2 3 4 5 6; do
  if [ $((i % 2)) -eq 1 ]; then sig=INT; expected=130; else sig=TERM; expected=143; fi
  run="$work/sig$i"
  "$laden" run "$case_file" --out "$run" "${common[@]}" > "$run.log" 2>&1 &
  pid=$!
  wait_for_start "$run" $pid
  delay=$(random_delay 0 0.5)
  sleep "$delay"
  kill -s $sig $pid 2>/dev/null
  wait $pid
  rc=$?
  if [ $rc -eq 0 ]; then echo "note sig$i: the run had ended before SIG$sig, ${delay} s after the start checkpoint"; continue; fi
  interrupted=$((interrupted+1))
  if [ $rc -ne $expected ] || [ "$(status "$run")" != "interrupted" ]; then
    echo "FAIL sig$i: SIG$sig at ${delay} s gave exit $rc and status '$(status "$run")', expected $expected and interrupted"
    failures=$((failures+1)); continue
  fi
  grep -q "continue with --restart" "$run.log" || { echo "FAIL sig$i: the log does not say how to continue"; failures=$((failures+1)); }
  restart_matches "$run" "sig$i" && echo "ok   sig$i: SIG$sig ${delay} s after the start checkpoint, exit $rc, the restart ends in $reference"
done
[ $interrupted -ge 3 ] || { echo "FAIL: only $interrupted of 6 runs were still running when signalled"; failures=$((failures+1)); }

killed=0
for i in $(seq 1 20); do
  run="$work/kill$i"
  "$laden" run "$case_file" --out "$run" "${common[@]}" > "$run.log" 2>&1 &
  pid=$!
  sleep "$(random_delay 0.05 0.7)"  # from the launch: some land in the set-up and the first writes
  kill -s KILL $pid 2>/dev/null
  wait $pid 2>/dev/null
  rc=$?
  [ $rc -eq 0 ] && continue
  killed=$((killed+1))
  if [ -f "$run/summary.json" ] && ! python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$run/summary.json" 2>/dev/null; then
    echo "FAIL kill$i: summary.json is not whole JSON"; failures=$((failures+1))
  fi
  [ -f "$run/checkpoint.bin" ] || continue  # killed before the start checkpoint was written
  restart_matches "$run" "kill$i" || true
done
echo "SIGKILL: $killed of 20 runs killed mid-run; every last checkpoint restarted unless listed above"
[ $killed -ge 10 ] || { echo "FAIL: only $killed of 20 runs were killed mid-run"; failures=$((failures+1)); }
[ $failures -eq 0 ]
