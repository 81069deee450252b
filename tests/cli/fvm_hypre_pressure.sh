#!/usr/bin/env bash
# The FVM with hypre's PCG + PFMG as the pressure solver (fvm.pressure_solver =
# "hypre_pfmg_cg", src/fvm/hypre_struct_solver.*) gives the default
# multigrid_cg's flow: the lid-driven cavity (a closed box: the singular
# pressure system), also periodic along z (9 cells), both solved to 1e-10. Two solutions within tol of the same discrete system
# differ by about tol in the velocity, so the kinetic energy and the peak speed
# of every sampled step agree to 1e-6 relative. A plain `laden run` (no mpirun):
# the adaptor initialises MPI itself.
set -u
laden=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
report() { echo "FAIL $1"; failures=$((failures + 1)); }

compare() {  # label, then the two run folders
  python3 - "$1" "$2/series.csv" "$3/series.csv" <<'PY' || report "$1: the series differ"
import csv, sys
label, a, b = sys.argv[1:4]
rows = [list(csv.DictReader(open(f))) for f in (a, b)]
assert len(rows[0]) == len(rows[1]) > 2, f"{label}: {len(rows[0])} vs {len(rows[1])} rows"
worst = 0.0
for ra, rb in zip(*rows):
    for key in ("kinetic_energy", "max_speed"):
        x, y = float(ra[key]), float(rb[key])
        worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1e-300))
iterations = [sum(float(r["pressure_iterations"]) for r in rs) / len(rs) for rs in rows]
print(f"{label}: worst relative difference {worst:.2e}; mean pressure iterations "
      f"multigrid_cg {iterations[0]:.1f}, hypre_pfmg_cg {iterations[1]:.1f}")
assert worst < 1e-6, f"{label}: {worst}"
PY
}

run() {  # case file, out folder, solver, more --set ...
  local case=$1 out=$2 solver=$3
  shift 3
  "$laden" run "$case" --out "$work/$out" --set fvm.pressure_solver="$solver" \
    --set fvm.pressure_tolerance=1e-10 "$@" > "$work/$out.txt" 2>&1 ||
    report "$out ($solver) failed: $(tail -5 "$work/$out.txt")"
}

cavity=$source_dir/cases/fvm/lid_driven_cavity.toml
for solver in multigrid_cg hypre_pfmg_cg; do
  run "$cavity" "cavity_$solver" $solver --set 'fvm.cells=[12,12,12]' --set case.end_time=0.1 \
    --set case.output_interval=0.1
done
compare cavity "$work/cavity_multigrid_cg" "$work/cavity_hypre_pfmg_cg"

# Periodic along z, of an odd extent (hypre's periodic wrap of the grid).
for solver in multigrid_cg hypre_pfmg_cg; do
  run "$cavity" "periodic_$solver" $solver --set 'fvm.cells=[12,12,9]' --set 'domain.periodic=["z"]' \
    --set case.end_time=0.1 --set case.output_interval=0.1
done
compare "periodic cavity" "$work/periodic_multigrid_cg" "$work/periodic_hypre_pfmg_cg"

grep -q 'hypre_pfmg_cg' "$work/cavity_hypre_pfmg_cg/summary.json" || report "summary.json does not name the solver"

if [ $failures -eq 0 ]; then echo "fvm_hypre_pressure: ok"; fi
exit $failures
