#!/usr/bin/env bash
# Weak scaling of the DEM over MPI ranks, counted rather than timed (the
# ranks share 2 cores here): a periodic bed of 12 x 12 x 6 spheres per rank,
# the domain stretched along x with the rank count (grid N x 1 x 1), run at
# 1, 2 and 4 ranks. Prints per rank: spheres owned, halo copies, halo bytes
# each step (72 bytes a copy: position, velocity, angular velocity),
# messages each step, and the wall time for what it is worth.
#   bash bench/dem_weak_scaling.sh [BUILD_DIR]
set -u
build=${1:-build}
laden="$build/src/laden"
[ -x "$laden" ] || { echo "missing $laden"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "machine: $(nproc --all) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); load average $(cut -d' ' -f1-3 /proc/loadavg)"
printf "%6s %10s %12s %14s %16s %18s %10s\n" ranks spheres "per rank" "halo per rank" "halo B per step" "messages per step" "wall s"
for n in 1 2 4; do
  cat > "$work/bed$n.toml" <<CASE
[case]
name = "weak_$n"
end_time = 0.02
output_interval = 0.0
[domain]
lo = [0.0, 0.0, 0.0]
hi = [$(awk "BEGIN{print 0.064*$n}"), 0.064, 0.06]
periodic = ["x", "y"]
[fluid]
method = "none"
[solids]
diameter = 0.004
density = 1200.0
[[solids.blocks]]
origin = [0.0025, 0.0025, 0.003]
counts = [$((12 * n)), 12, 6]
spacing = 0.0053
jitter = 0.3
[dem]
kn = 2000.0
time_step = 2e-5
CASE
  mpirun --oversubscribe -np "$n" "$laden" run "$work/bed$n.toml" --out "$work/w$n" --set "parallel.processors=[$n,1,1]" > "$work/w$n.log" 2>&1 \
    || { echo "ranks $n: run failed"; tail -3 "$work/w$n.log"; continue; }
  python3 - "$work/w$n/summary.json" "$n" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); n = int(sys.argv[2]); r = d["results"]
halo = r["halo_spheres"] / n
swaps = r["halo_exchanges_per_step"]
# Each step: one sendrecv per swap (halo update), two allreduces (speed and
# leaving flag; contact count); the signal check every 64 steps is not counted.
print(f"{n:6d} {r['spheres']:10d} {r['largest_rank_spheres']:12.0f} {halo:14.0f} {72 * halo:16.0f} {swaps + 2:18d} {d['wall_time_s']:10.2f}")
PY
done
