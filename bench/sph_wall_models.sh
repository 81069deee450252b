#!/usr/bin/env bash
# sph.wall.model side by side in one script: the 21,168-particle water box of
# bench_sph_water_box (no-slip walls, open top, from a hydrostatic start)
# closed by the paper's ghosts and by the fixed wall particles of Adami et
# al. 2012, 1 thread, STEPS steps each (default 400), alternating, REPEATS
# times each (default 3). Prints the CPU and each run's CPU seconds and
# particle-steps per CPU second (issue 13's target: adami at most 1.3x the
# ghosts' cost per step).
# Usage: bench/sph_wall_models.sh BUILD_DIR [REPEATS] [STEPS]
set -u
build=${1:-build}
repeats=${2:-3}
steps=${3:-400}
bench="$build/bench/bench_sph_water_box"
echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), family $(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2 | tr -d ' '), model $(grep -m1 '^model[[:space:]]' /proc/cpuinfo | cut -d: -f2 | tr -d ' ')"
for r in $(seq "$repeats"); do
  for model in ghost adami; do
    flag=""
    [ "$model" = adami ] && flag="--wall-model=adami"
    line=$(OMP_NUM_THREADS=1 "$bench" --profile-steps="$steps" $flag | grep '^wall ') || { echo "run failed ($model)"; exit 1; }
    echo "run $r  $model: $line"
  done
done
