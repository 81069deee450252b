#!/usr/bin/env bash
# The shipped example cases/examples/sedimenting_suspension.toml measures with
# monitors alone (TOML, no C++). Its numbers are checked against answers the
# code does not compute:
#   - every monitor writes monitors/<name>.csv (first column t) and its last
#     values and time means into summary.json;
#   - layer (region_average over the lower 5 cm, which holds the whole bed at
#     the end): solid volume fraction = N pi d^3 / 6 / V_box, to 1e-9;
#   - bed (solids): the settled bed's packing fraction from the level below
#     which 95 % of the solid volume lies, 0.95 N V / (A level), between random
#     loose packing of frictional spheres (0.55, Onoda and Liniger 1990,
#     Phys. Rev. Lett. 64, 2727) and random close packing (0.64, Scott and
#     Kilgour 1969, J. Phys. D 2, 863);
#   - probe: above the bed, where the fluid is nearly at rest, the pressure is
#     hydrostatic below the open top, rho_f g (0.2 - z), to 2 %.
set -u
laden=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! "$laden" run "$source_dir/cases/examples/sedimenting_suspension.toml" --out "$work/run" > "$work/console.txt" 2>&1; then
  echo "FAIL the example did not run:"; tail -5 "$work/console.txt"; exit 1
fi
python3 - "$work/run" <<'PY'
import csv, json, math, os, sys
run = sys.argv[1]
failures = []
summary = json.load(open(os.path.join(run, "summary.json")))
monitors = summary["results"].get("monitors", {})
for name in ["dp", "bed", "probe", "layer", "energy"]:
    path = os.path.join(run, "monitors", name + ".csv")
    if not os.path.exists(path):
        failures.append(f"no {path}")
        continue
    header = next(csv.reader(open(path)))
    if header[0] != "t":
        failures.append(f"{name}.csv: first column {header[0]}")
    if name not in monitors or "last" not in monitors[name] or "mean" not in monitors[name]:
        failures.append(f"summary.json: no results.monitors.{name} with last and mean")
n, d = 1440, 0.004
volume = n * math.pi * d ** 3 / 6
area, box = 0.06 * 0.06, 0.06 * 0.06 * 0.05
solid_fraction = monitors["layer"]["last"]["solid_fraction"]
expected = volume / box
print(f"layer solid fraction {solid_fraction:.9f}, expected {expected:.9f}")
if abs(solid_fraction - expected) > 1e-9 * expected:
    failures.append(f"layer: solid fraction {solid_fraction} against {expected}")
level = monitors["bed"]["last"]["level"]
packing = 0.95 * volume / (area * level)
print(f"bed: 95 % of the solid volume below {level:.5f} m: packing fraction {packing:.3f}")
if not 0.55 <= packing <= 0.64:
    failures.append(f"bed: packing fraction {packing:.3f} outside random loose to close packing [0.55, 0.64]")
p = monitors["probe"]["last"]["p_2"]
hydrostatic = 1000.0 * 9.81 * (0.2 - 0.15)
print(f"probe at z = 0.15 m: p = {p:.1f} Pa, hydrostatic {hydrostatic:.1f} Pa")
if abs(p - hydrostatic) > 0.02 * hydrostatic:
    failures.append(f"probe: p = {p} against hydrostatic {hydrostatic}")
for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
PY
