#!/usr/bin/env bash
# Side by side: laden's SPH water box (bench_sph_water_box, 21,168 particles,
# 2 threads) and the same box in LIGGGHTS SPH (bench/liggghts/water_box.in,
# mpirun -np 2). Prints particle-steps per second of both and their ratio.
# Usage: bench/sph_vs_liggghts.sh [build-folder] [liggghts-steps]
set -euo pipefail
build=${1:-build}
steps=${2:-300}
here=$(cd "$(dirname "$0")" && pwd)
# On a shared, oversubscribed machine spinning OpenMP threads lose their core
# at every barrier; yielding keeps the 2-thread figure meaningful.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
bench="$build/bench/bench_sph_water_box"
[ -x "$bench" ] || { echo "missing $bench: build the bench_sph_water_box target" >&2; exit 2; }
command -v liggghts > /dev/null || { echo "liggghts not installed: make bench-deps" >&2; exit 2; }

laden_rate=$("$bench" --benchmark_filter='particles:21000/threads:2' --benchmark_format=csv 2> /dev/null |
  awk -F, '/BM_SphWaterBox/ { for (i = 1; i <= NF; i++) if (h[i] == "items_per_second") print $i }
           NR == 1 || /^name/ { for (i = 1; i <= NF; i++) h[i] = $i }' | tail -1)

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && mpirun --allow-run-as-root -np 2 liggghts -in "$here/liggghts/water_box.in" -var steps "$steps" \
   -log none > liggghts.out 2>&1) || { tail -5 "$work/liggghts.out" >&2; exit 3; }
loop=$(grep -a "Loop time" "$work/liggghts.out" | awk '{print $4}')
liggghts_rate=$(awk -v t="$loop" -v s="$steps" 'BEGIN { printf "%.0f", 21168 * s / t }')

printf 'laden    SPH, 21168 particles, 2 threads: %12.0f particle-steps/s\n' "$laden_rate"
printf 'LIGGGHTS SPH, 21168 particles, 2 ranks:   %12.0f particle-steps/s (%s steps in %s s)\n' \
  "$liggghts_rate" "$steps" "$loop"
awk -v a="$laden_rate" -v b="$liggghts_rate" 'BEGIN { printf "ratio laden / LIGGGHTS: %.2f\n", a / b }'
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) (2 cores; other jobs distort both figures alike)"
