#!/usr/bin/env bash
# Exact restart: running to 2T, or to T and then restarting from the
# checkpoint to 2T, must end in bit-identical states (same state_digest in
# summary.json). A run with perturbed physics must not (the check can fail),
# and a restart into it is refused as a checkpoint of another case.
set -u
laden=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

digest() { grep -o '"state_digest": "[0-9a-f]*"' "$1/summary.json" | cut -d'"' -f4; }

check_case() {  # name, case file, T, a perturbing override, extra --set arguments...
  local name=$1 case_file=$2 T=$3 perturb=$4
  shift 4
  local T2
  T2=$(awk "BEGIN{print 2*$T}")
  local common=(--threads 2 --set case.checkpoint_interval=$T --set case.output_interval=0 "$@")
  "$laden" run "$case_file" --out "$work/$name.straight" --set case.end_time=$T2 "${common[@]}" > "$work/$name.log" 2>&1 || { echo "FAIL $name: straight run failed"; cat "$work/$name.log"; failures=$((failures+1)); return; }
  "$laden" run "$case_file" --out "$work/$name.half" --set case.end_time=$T "${common[@]}" >> "$work/$name.log" 2>&1 || { echo "FAIL $name: first half failed"; failures=$((failures+1)); return; }
  "$laden" run "$case_file" --out "$work/$name.resumed" --set case.end_time=$T2 --restart "$work/$name.half/checkpoint.bin" "${common[@]}" >> "$work/$name.log" 2>&1 || { echo "FAIL $name: restart failed"; cat "$work/$name.log"; failures=$((failures+1)); return; }
  local a b
  a=$(digest "$work/$name.straight")
  b=$(digest "$work/$name.resumed")
  if [ -z "$a" ] || [ "$a" != "$b" ]; then
    echo "FAIL $name: straight $a, resumed $b"; failures=$((failures+1))
  else
    echo "ok   $name: straight and resumed runs end in the same state ($a)"
  fi
  # The digest tells other physics apart: the perturbed case to T ends elsewhere.
  "$laden" run "$case_file" --out "$work/$name.other" --set case.end_time=$T "${common[@]}" --set "$perturb" >> "$work/$name.log" 2>&1
  local c h
  c=$(digest "$work/$name.other")
  h=$(digest "$work/$name.half")
  if [ -z "$c" ] || [ "$c" = "$h" ]; then echo "FAIL $name: a changed run gave the same digest ($c)"; failures=$((failures+1)); fi
  # A restart into a case with other physics is refused (the checkpoint's identity).
  "$laden" run "$case_file" --out "$work/$name.refused" --set case.end_time=$T2 --restart "$work/$name.half/checkpoint.bin" "${common[@]}" --set "$perturb" > "$work/$name.refused.txt" 2>&1
  local rc=$?
  if [ $rc -ne 2 ] || ! grep -q "another case" "$work/$name.refused.txt"; then echo "FAIL $name: a restart with $perturb gave exit code $rc, expected 2 (another case)"; failures=$((failures+1)); fi
}

check_case poiseuille "$src/cases/paper/poiseuille.toml" 0.002 "fluid.gravity=[9,0,0]" --set "sph.analysis.times=[0.001]"
[ -f "$src/cases/demo/settling_bed.toml" ] && check_case settling_bed "$src/cases/demo/settling_bed.toml" 0.02 "solids.gravity=[0,0,-9]"
# Coupled runs: the checkpoint holds the fluid, the DEM, the coupling's fields
# and the analysis; the restart falls after the release (two-way forces on).
single="$src/cases/paper/single_particle.toml"
check_case sph_dem_single "$single" 0.03 "fluid.viscosity=0.002" --set fluid.method=sph --set sph.spacing=0.008 \
  --set sph.smoothing_length=0.012 --set sph.settling.duration=0.01 --set coupling.release_time=0.02 \
  --set sph.packing.steps=50 --set sph.packing.gravity_duration=0.01  # the restart packs again: 50 steps and 0.01 s under gravity keep both stages in the test, the case's 5000 steps and 1 s cost 25 s a run
check_case fvm_dem_single "$single" 0.05 "fluid.viscosity=0.002" --set fluid.method=fvm --set coupling.release_time=0.03
# The block-settling analysis (layer fractions, level pressures, the FVM's
# per-layer history) continues across the restart too.
check_case fvm_dem_block "$src/cases/paper/porous_block_settling.toml" 0.04 "fluid.viscosity=0.002" --set fluid.method=fvm \
  --set coupling.release_time=0.03 --set solids.t_damp=0.02 --set coupling.analysis.steady_after=0.01
# SPH block settling, restarted while the fluid-only reference run still
# advances (it is dropped at the release, 0.03 s).
check_case sph_dem_block "$src/cases/paper/porous_block_settling.toml" 0.02 "fluid.viscosity=0.002" \
  --set "domain.hi=[0.03731, 0.03731, 0.24]" --set "sph.fill[0].hi=[0.03731, 0.03731, 0.1834]" \
  --set "solids.blocks[0].counts=[7, 7, 10]" --set "solids.blocks[0].origin=[0.002665, 0.002665, 0.102]" \
  --set coupling.release_time=0.03 --set sph.settling.duration=0.01 --set solids.t_damp=0.02 \
  --set "monitors[0].level2=0.16" --set coupling.analysis.steady_after=0.005
[ $failures -eq 0 ]
