#!/usr/bin/env bash
# The 4410-sphere DEM bed (cases/dem/lattice_bed_4410.toml, 10,000 steps of
# 1e-5 s) side by side on this machine: one process with 1 and 2 OpenMP
# threads, and mpirun with 2 ranks x 1 thread (grid chosen, and 1 x 1 x 2
# along the bed's height). Each configuration runs RUNS times; the script
# prints sphere-steps per second from summary.json's wall time (set-up
# included), the halo per rank, and the ratio 2 ranks / 2 threads.
#   bash bench/dem_ranks.sh [BUILD_DIR] [RUNS]
set -u
build=${1:-build}
runs=${2:-3}
laden="$build/src/laden"
here=$(cd "$(dirname "$0")/.." && pwd)
case_file="$here/cases/dem/lattice_bed_4410.toml"
[ -x "$laden" ] || { echo "missing $laden"; exit 1; }
command -v mpirun > /dev/null || { echo "missing mpirun: make deps installs openmpi-bin"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "machine: $(nproc --all) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); load average $(cut -d' ' -f1-3 /proc/loadavg)"
steps=10000
field() { python3 -c "import json,sys; d=json.load(open('$1/summary.json')); r=d['results']; print($2)"; }

declare -A best
measure() {  # label, command... (EXTRA: more --set arguments)
  local label=$1; shift
  local rates=""
  for r in $(seq "$runs"); do
    "$@" run "$case_file" --out "$work/$label.$r" --set case.end_time=0.1 --set case.output_interval=0 ${EXTRA:-} > "$work/$label.$r.log" 2>&1 \
      || { echo "$label: run failed"; tail -3 "$work/$label.$r.log"; return; }
    rates="$rates $(field "$work/$label.$r" "round(r['spheres'] * $steps / d['wall_time_s'])")"
  done
  best[$label]=$(echo $rates | tr ' ' '\n' | sort -n | tail -1)
  local extra=""
  [ -e "$work/$label.1/summary.json" ] && extra=$(field "$work/$label.1" "'ranks %d, grid %s, halo copies %s, largest rank %s spheres' % (d['ranks'], d['processors'], r.get('halo_spheres', 0), r.get('largest_rank_spheres', r['spheres']))")
  echo "$label: sphere-steps/s $rates (best ${best[$label]}); $extra; digest $(field "$work/$label.1" "d['state_digest']")"
}
measure "1 rank x 1 thread" env OMP_NUM_THREADS=1 "$laden"
measure "1 rank x 2 threads" env OMP_NUM_THREADS=2 "$laden"
measure "2 ranks x 1 thread" env OMP_NUM_THREADS=1 mpirun --oversubscribe -np 2 "$laden"
EXTRA="--set parallel.processors=[1,1,2]" measure "2 ranks x 1 thread, 1x1x2" env OMP_NUM_THREADS=1 mpirun --oversubscribe -np 2 "$laden"
python3 -c "
a=${best['2 ranks x 1 thread']:-0}; b=${best['1 rank x 2 threads']:-1}; c=${best['1 rank x 1 thread']:-1}
print(f'2 ranks / 2 threads: {a/b:.2f};  2 ranks / 1 thread: {a/c:.2f};  2 threads / 1 thread: {b/c:.2f}')"
