#!/usr/bin/env bash
# Side-by-side throughput of laden's FVM solver and OpenFOAM's icoFoam on the
# 3D lid-driven cavity of issue 5: 0.1 m cube, lid 1 m/s, nu = 0.01 (Re = 10),
# CELLS^3 cells, STEPS steps at Courant 0.3 (the same fixed dt for both), the
# same pressure tolerance (OpenFOAM's normalised residual; laden normalises its
# pressure-increment residual the same way, fvm.pressure_residual = full_pressure).
# Reports cell-steps/s of laden on 1 and 2 threads, icoFoam on 2 MPI ranks (and
# 1 with ICOFOAM_SERIAL=1), the ratio, and the transfer-grid porosity cost.
#
#   bash bench/fvm_vs_icofoam.sh [build-dir] [out-dir]
# Environment: CELLS (64), STEPS (50), P_TOLERANCE (1e-6), P_SOLVER (PCG or GAMG),
#              ICOFOAM_SERIAL (0), OMP_WAIT_POLICY (passive: idle threads sleep, and
#              MPI ranks yield, which keeps both codes usable on a shared machine;
#              set active on a dedicated one).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-build}"
out="${2:-out/bench/fvm_vs_icofoam}"
cells="${CELLS:-64}"
steps="${STEPS:-50}"
tolerance="${P_TOLERANCE:-1e-6}"
p_solver="${P_SOLVER:-PCG}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
if [[ "$OMP_WAIT_POLICY" == passive ]]; then export OMPI_MCA_mpi_yield_when_idle=1; fi
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg), OMP_WAIT_POLICY=$OMP_WAIT_POLICY"

bench="$build/bench/bench_fvm_lid_driven_cavity"
transfer="$build/bench/bench_fvm_transfer_grid"
if [[ ! -x "$bench" || ! -x "$transfer" ]]; then
  cmake --build "$build" --target bench_fvm_lid_driven_cavity bench_fvm_transfer_grid -j 2 >/dev/null
fi
dt=$(python3 -c "print(0.3 * 0.1 / $cells / 1.0)")
end_time=$(python3 -c "print($steps * $dt)")

rate_of() { sed -n 's/^cell_steps_per_second=//p' "$1"; }
cpu_rate_of() { sed -n 's/^cell_steps_per_cpu_second=//p' "$1"; }

echo "== laden fvm: ${cells}^3 cells, $steps steps, dt = $dt s, pressure tolerance $tolerance"
for threads in 1 2; do
  OMP_NUM_THREADS=$threads OMP_PROC_BIND=close "$bench" --cells "$cells" --steps "$steps" --courant 0.3 \
    --tolerance "$tolerance" --threads "$threads" | tee "$out/laden_${threads}threads.log"
done
laden1=$(rate_of "$out/laden_1threads.log")
laden2=$(rate_of "$out/laden_2threads.log")
laden1_cpu=$(cpu_rate_of "$out/laden_1threads.log")
laden2_cpu=$(cpu_rate_of "$out/laden_2threads.log")

icofoam_rate() {  # log, ranks -> "wall-rate cpu-rate" in cell-steps/s
  # Wall: the last ClockTime (whole seconds, includes start-up); cpu: rank 0's
  # ExecutionTime times the ranks, i.e. cell-steps per cpu-second of all ranks.
  python3 - "$1" "$2" "$cells" "$steps" <<'PY'
import re, sys
log, ranks, n, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
text = open(log).read()
done = len(re.findall(r"^Time = ", text, re.M))
cpu = [float(m) for m in re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)]
wall = [float(m) for m in re.findall(r"ClockTime = ([0-9.eE+-]+) s", text)]
if not cpu or done < steps:
    print("nan nan"); sys.exit()
print(f"{n**3 * steps / max(wall[-1], 1e-9):.6g} {n**3 * steps / (ranks * cpu[-1]):.6g}")
PY
}

ico2="n/a"; ico1="n/a"; ico2_cpu="n/a"; ico1_cpu="n/a"
if command -v icoFoam >/dev/null 2>&1; then
  export WM_PROJECT_DIR=/usr/share/openfoam
  # shellcheck disable=SC1091
  [[ -f "$WM_PROJECT_DIR/etc/bashrc" ]] && { set +eu; source "$WM_PROJECT_DIR/etc/bashrc" >/dev/null 2>&1; set -eu; }
  case_dir="$out/icofoam_cavity3d"
  rm -rf "$case_dir"
  cp -r "$here/openfoam/cavity3d" "$case_dir"
  sed -i "s/CELLS/$cells/g" "$case_dir/system/blockMeshDict"
  sed -i "s/DELTA_T/$dt/; s/END_TIME/$end_time/" "$case_dir/system/controlDict"
  sed -i "s/P_SOLVER/$p_solver/; s/P_TOLERANCE/$tolerance/" "$case_dir/system/fvSolution"
  (cd "$case_dir" && blockMesh > log.blockMesh 2>&1 && decomposePar -force > log.decomposePar 2>&1)
  echo "== icoFoam ($p_solver, tolerance $tolerance): 2 MPI ranks"
  (cd "$case_dir" && mpirun --allow-run-as-root --oversubscribe -np 2 icoFoam -parallel > log.icoFoam.2 2>&1)
  read -r ico2 ico2_cpu < <(icofoam_rate "$case_dir/log.icoFoam.2" 2)
  grep -E "^ExecutionTime" "$case_dir/log.icoFoam.2" | tail -1
  echo "icoFoam 2 ranks: $ico2 cell-steps/s"
  if [[ "${ICOFOAM_SERIAL:-0}" == 1 ]]; then
    echo "== icoFoam: 1 rank"
    (cd "$case_dir" && icoFoam > log.icoFoam.1 2>&1)
    read -r ico1 ico1_cpu < <(icofoam_rate "$case_dir/log.icoFoam.1" 1)
    echo "icoFoam 1 rank: $ico1 cell-steps/s"
  fi
else
  echo "icoFoam not found: run 'make bench-deps' (Debian package openfoam)"
fi

echo "== transfer grid: porosity of the 21 x 21 x 10 block (4410 spheres) at 40^3 sub-cells per cell"
"$transfer" | tee "$out/transfer_grid.log"

python3 - "$laden1" "$laden2" "$ico2" "$ico1" "$laden1_cpu" "$laden2_cpu" "$ico2_cpu" "$ico1_cpu" <<'PY' | tee "$out/summary.txt"
import sys
def number(x):
    try:
        return float(x)
    except ValueError:
        return float("nan")
l1, l2, i2, i1, c1, c2, ci2, ci1 = (number(x) for x in sys.argv[1:9])
print("                      wall-clock rate        per cpu-second (all threads/ranks)")
print(f"laden fvm, 1 thread : {l1/1e6:8.3f} M cell-steps/s   {c1/1e6:8.3f} M")
print(f"laden fvm, 2 threads: {l2/1e6:8.3f} M cell-steps/s   {c2/1e6:8.3f} M")
print(f"icoFoam,   2 ranks  : {i2/1e6:8.3f} M cell-steps/s   {ci2/1e6:8.3f} M")
if i1 == i1:
    print(f"icoFoam,   1 rank   : {i1/1e6:8.3f} M cell-steps/s   {ci1/1e6:8.3f} M")
print(f"ratio laden 2 threads / icoFoam 2 ranks: wall {l2/i2:.2f}, cpu {c2/ci2:.2f}  (target >= 3)")
print(f"ratio laden 1 thread  / icoFoam 2 ranks: wall {l1/i2:.2f}")
PY
