#!/usr/bin/env bash
# The FVM's pressure solvers side by side at one rank and one thread
# (docs/parallel.md, "Pressure solver for the FVM over ranks: measured"):
#  1. bench_fvm_pressure_solvers: the projection's systems (the paper's
#     porous-block settling grid, boxes of 64^3 and 128^3, open top and closed)
#     solved by multigrid_cg, hypre_pfmg_cg and hypre_smg_cg to the same laden
#     tolerance: set-up and solve times (min of RUNS, spread), iterations;
#  2. a whole `laden run` of cases/paper/porous_block_settling.toml with the
#     FVM fluid (quick: 2 s of the 4.5 s, the block released at 1 s) and cases/fvm/lid_driven_cavity.toml
#     (32^3, 0.1 s) with each pressure solver: wall time (min of RUNS, spread)
#     and the agreement of the results.
#   bash bench/fvm_pressure_solvers.sh [BUILD_DIR] [RUNS]
set -u
build=${1:-build}
runs=${2:-3}
laden="$build/src/laden"
bench="$build/bench/bench_fvm_pressure_solvers"
here=$(cd "$(dirname "$0")/.." && pwd)
[ -x "$laden" ] && [ -x "$bench" ] || { echo "missing $laden or $bench (cmake --build $build)"; exit 1; }
export OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc --all) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "one rank, OMP_NUM_THREADS=1"
echo
echo "== 1. per solve"
"$bench" --repeat "$runs"
echo
echo "== 2. whole runs"
whole() {  # label, case file, more --set ...
  local label=$1 case_file=$2
  shift 2
  for solver in multigrid_cg hypre_pfmg_cg; do
    for r in $(seq "$runs"); do
      "$laden" run "$case_file" --out "$work/$label.$solver.$r" --set fvm.pressure_solver=$solver "$@" \
        > "$work/$label.$solver.$r.log" 2>&1 || { echo "$label $solver: run failed"; tail -3 "$work/$label.$solver.$r.log"; }
    done
  done
  python3 - "$label" "$work" "$runs" <<'PY'
import json, sys
label, work, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
def load(solver, r):
    return json.load(open(f"{work}/{label}.{solver}.{r}/summary.json"))
def numbers(x, prefix=""):
    if isinstance(x, dict):
        for k, v in x.items(): yield from numbers(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(x, list):
        for i, v in enumerate(x): yield from numbers(v, f"{prefix}[{i}]")
    elif isinstance(x, (int, float)) and not isinstance(x, bool):
        yield prefix, float(x)
times = {}
for solver in ("multigrid_cg", "hypre_pfmg_cg"):
    walls = [load(solver, r)["wall_time_s"] for r in range(1, runs + 1)]
    times[solver] = min(walls)
    print(f"{label:28s} {solver:14s} wall {min(walls):7.2f} s  spread {100 * (max(walls) - min(walls)) / min(walls):4.0f}%  "
          f"steps {load(solver, 1)['steps']}")
a = dict(numbers(load("multigrid_cg", 1)["results"]))
b = dict(numbers(load("hypre_pfmg_cg", 1)["results"]))
skip = lambda key: "iterations" in key or "residual" in key
for key in a.keys() & b.keys():
    if skip(key):
        print(f"{label:28s} {key}: multigrid_cg {a[key]:.3g}, hypre_pfmg_cg {b[key]:.3g}")
# Every result but the solvers' own imprint (iteration counts, the continuity
# residual the pressure tolerance leaves); a value at round-off of its kind
# (below 1e-9 of the largest magnitude of the results) is compared absolutely.
skip = lambda key: "iterations" in key or "residual" in key
largest = max((abs(v) for k, v in a.items() if not skip(k)), default=1.0)
worst, where = 0.0, ""
for key in a.keys() & b.keys():
    if skip(key):
        continue
    scale = max(abs(a[key]), abs(b[key]), 1e-9 * largest)
    if abs(a[key] - b[key]) / scale > worst:
        worst, where = abs(a[key] - b[key]) / scale, key
print(f"{label:28s} hypre / multigrid wall time (hypre's includes its MPI initialisation) {times['hypre_pfmg_cg'] / times['multigrid_cg']:.2f}; "
      f"results: worst relative difference {worst:.2e} ({where or 'all equal'})")
PY
}
whole porous_block_settling "$here/cases/paper/porous_block_settling.toml" --set fluid.method=fvm \
  --set case.end_time=2.0 --set case.output_interval=0
whole lid_driven_cavity_32 "$here/cases/fvm/lid_driven_cavity.toml" --set case.end_time=0.1 \
  --set case.output_interval=0
