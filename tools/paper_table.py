"""The comparison table: one row for each number the paper states (and the
validation numbers it shows as figures), with the columns paper, laden SPH,
laden FVM, analytic, difference. The paper's numbers appear only in the
"paper" column; every other number comes from the runs."""
import math

from paper_runs import NOT_APPLICABLE as NA
from paper_runs import Missing, is_number

DIAMETERS_MM = (2, 4, 8)
PAPER_EPS = {2: 0.999, 4: 0.992, 8: 0.935}  # the paper, section "Solid particle sedimentation test"


def row(id, quantity, paper, sph, fvm, analytic, ref_sph=None, ref_fvm=None, unit="", note=None):
    """ref_sph / ref_fvm: what the difference column compares each method with
    (default: the analytic value, else the paper's number); note: a difference
    text of its own instead."""
    return dict(id=id, quantity=quantity + (f" [{unit}]" if unit else ""), paper=paper, sph=sph, fvm=fvm,
                analytic=analytic, ref_sph=ref_sph, ref_fvm=ref_fvm, note=note)


def layer_range(runs, name, layers):
    """(min, max) of the layer fluid fraction over the given layers (1-based), or Missing."""
    ranges = runs.result(name, "layer_fluid_fraction_range")
    if not isinstance(ranges, list):
        return ranges
    picked = [ranges[l - 1] for l in layers if l - 1 < len(ranges)]
    if not picked:
        return NA
    return (min(r[0] for r in picked), max(r[1] for r in picked))


def cell_fraction(runs, name, d):
    """1 - V_sphere / V_cell: the FVM fraction of a sphere wholly inside one cell."""
    size = runs.result(name, "cell_size")
    if not isinstance(size, list):
        return size
    return 1.0 - math.pi * d ** 3 / 6.0 / (size[0] * size[1] * size[2])


def block_superficial_density(runs, name="block_settling_sph"):
    """Mean superficial density of the fluid in the middle two sphere layers of the block at release."""
    release = runs.parameter(name, "coupling.release_time")
    series = runs.table(name, "series.csv")
    if not is_number(release) or series is None:
        return Missing("not run")
    frame = runs.fluid_frame(name, release)
    if not frame or "density" not in frame:
        return Missing("n/a (no fluid frame)")
    bottom = series["z_block"][0]
    lo, hi = bottom + 4 * 0.00533, bottom + 6 * 0.00533  # layers 5-6 of the paper's 10
    values = [rho for z, rho in zip(frame["points"][2::3], frame["density"]) if lo <= z <= hi]
    return sum(values) / len(values) if values else NA


def raised_hydrostatic(runs, name, raised=True):
    """rho_f g depth at the lowest slab of the fluid-only level, plus (raised) the
    rise rho_f g V_s / A of the level the block displaces (an SPH free surface)."""
    p = runs.table(name, "profiles/pressure_init.csv")
    if p is None:
        return Missing("not run")
    rise = runs.result(name, "bottom_pressure_increase_expected") if raised else 0.0
    return p["p_hydrostatic"][0] + rise if is_number(rise) else rise


def rows(runs):
    out = []
    out.append(row("poiseuille_l2", "Poiseuille: largest relative L2 error of the three profiles",
                   "good agreement, SPH slightly faster", runs.result("poiseuille", "max_rel_l2_error"), NA, 0.0))
    for kernel in ("cubic", "quintic"):
        name = f"cylinder_{kernel}"
        out.append(row(f"cylinder_{kernel}_mean_velocity", f"cylinder lattice, {kernel} spline: mean velocity",
                       "close to FEM (quintic closer)", runs.result(name, "mean_velocity"), NA,
                       runs.result(name, "reference_mean_velocity"), unit="m/s"))
    out.append(row("hydrostatic_pressure_error", "hydrostatic column: largest relative layer pressure error",
                   "(test of the boundary model)", runs.result("hydrostatic", "max_relative_pressure_error"), NA, 0.0))
    for d in DIAMETERS_MM:
        out.append(row(f"eps_d{d}", f"fluid fraction at a d = {d} mm sphere (one-way)", PAPER_EPS[d],
                       runs.result(f"single_d{d}_oneway_sph", "fluid_fraction_at_particle"),
                       runs.result(f"single_d{d}_oneway_fvm", "fluid_fraction_at_particle"),
                       cell_fraction(runs, f"single_d{d}_oneway_fvm", d * 1e-3), ref_sph=PAPER_EPS[d]))
        out.append(row(f"eps_in_cell_d{d}", f"FVM fluid fraction while the d = {d} mm sphere is inside one cell",
                       PAPER_EPS[d], NA, runs.result(f"single_d{d}_oneway_fvm", "in_cell_fluid_fraction"),
                       cell_fraction(runs, f"single_d{d}_oneway_fvm", d * 1e-3)))
        analytic = runs.result(f"single_d{d}_oneway_sph", "analytic_terminal_velocity")
        for mode, paper in (("oneway", "SPH overlaps analytic; FVM a bit faster" if d == 8 else "all five curves agree"),
                            ("twoway", "SPH slower, FVM faster than one-way" if d == 8 else "all five curves agree")):
            out.append(row(f"terminal_velocity_d{d}_{mode}", f"terminal velocity, d = {d} mm, {mode.replace('way', '-way')}",
                           paper, runs.result(f"single_d{d}_{mode}_sph", "terminal_velocity"),
                           runs.result(f"single_d{d}_{mode}_fvm", "terminal_velocity"), analytic,
                           ref_fvm=runs.result(f"single_d{d}_oneway_fvm", "analytic_terminal_velocity"), unit="m/s"))
    for d in DIAMETERS_MM:
        ratio = [_ratio(runs.result(f"single_d{d}_twoway_{m}", "terminal_velocity"),
                        runs.result(f"single_d{d}_oneway_{m}", "terminal_velocity")) for m in ("sph", "fvm")]
        out.append(row(f"twoway_over_oneway_d{d}", f"terminal velocity two-way / one-way, d = {d} mm",
                       "below 1 (SPH), above 1 (FVM)" if d == 8 else "about 1", ratio[0], ratio[1], 1.0))
    out.append(row("in_cell_terminal_velocity_d8", "FVM terminal velocity of the d = 8 mm sphere while inside one cell",
                   "analytic at eps = 0.935", NA, runs.result("single_d8_oneway_fvm", "in_cell_terminal_velocity"),
                   runs.result("single_d8_oneway_fvm", "in_cell_analytic_terminal_velocity"), unit="m/s"))
    out.append(row("block_flow_velocity", "porous block flow: steady velocity", "0.896 (SPH), 0.953 (FVM)",
                   runs.result("block_flow_sph", "steady_velocity"), runs.result("block_flow_fvm", "steady_velocity"),
                   either(runs, "block_flow", "analytic_velocity_uniform"), ref_sph=0.896, ref_fvm=0.953, unit="m/s"))
    out.append(row("block_flow_analytic_uniform", "porous block flow: analytic velocity at eps = 0.779", 0.856, NA, NA,
                   either(runs, "block_flow", "analytic_velocity_uniform"), unit="m/s"))
    out.append(row("block_flow_vs_own_eps", "porous block flow: steady velocity against the analytic one at the "
                   "method's own layer eps", "FVM overlaps; SPH within 1%",
                   runs.result("block_flow_sph", "steady_velocity"), runs.result("block_flow_fvm", "steady_velocity"), NA,
                   ref_sph=runs.result("block_flow_sph", "analytic_velocity_measured"),
                   ref_fvm=runs.result("block_flow_fvm", "analytic_velocity_measured"), unit="m/s"))
    out.append(row("block_superficial_density", "superficial density in the middle of the block after initialisation",
                   779, block_superficial_density(runs), NA,
                   _times(1000.0, runs.result("block_settling_sph", "lattice_fluid_fraction")), unit="kg/m^3"))
    out.append(row("bottom_pressure_init", "bottom pressure after initialisation (lowest slab)", 2780,
                   runs.result("block_settling_sph", "bottom_pressure_init"),
                   runs.result("block_settling_fvm", "bottom_pressure_init"),
                   raised_hydrostatic(runs, "block_settling_sph"),
                   ref_fvm=raised_hydrostatic(runs, "block_settling_fvm", raised=False), unit="Pa"))
    out.append(row("bottom_pressure_increase", "bottom pressure increase from the block", "82 (expected 115)",
                   runs.result("block_settling_sph", "bottom_pressure_increase_init"),
                   runs.result("block_settling_fvm", "bottom_pressure_increase_init"),
                   runs.result("block_settling_sph", "bottom_pressure_increase_expected"), unit="Pa"))
    out.append(row("time_to_bottom", "block settling: time from release to the bottom wall", 3.14,
                   runs.result("block_settling_sph", "time_to_bottom"), runs.result("block_settling_fvm", "time_to_bottom"),
                   runs.result("block_settling_sph", "analytic_time_to_bottom_measured"),
                   ref_fvm=runs.result("block_settling_fvm", "analytic_time_to_bottom_measured"), unit="s"))
    out.append(row("settling_velocity", "block settling velocity (steady part)", "about 2% off analytic (SPH eps)",
                   runs.result("block_settling_sph", "settling_velocity"),
                   runs.result("block_settling_fvm", "settling_velocity"),
                   runs.result("block_settling_sph", "analytic_settling_velocity_measured"),
                   ref_fvm=runs.result("block_settling_fvm", "analytic_settling_velocity_measured"), unit="m/s"))
    out.append(row("settling_velocity_uniform", "analytic block settling velocity at eps = 0.779", NA, NA, NA,
                   either(runs, "block_settling", "analytic_settling_velocity_uniform"), unit="m/s"))
    for label, layers, paper in (("outer", (1, 10), "0.778-0.929"), ("middle", range(3, 9), "0.776-0.788")):
        rng = layer_range(runs, "block_settling_fvm", layers)
        out.append(row(f"fvm_layer_eps_{label}", f"FVM layer fluid fraction during settling, {label} layers "
                       f"({', '.join(str(l) for l in layers) if label == 'outer' else '3-8'}), min-max", paper, NA,
                       rng, NA))
    out.append(row("pressure_difference", "pressure difference, levels 1-2 (mean while settling)",
                   "SPH about 5% off analytic; FVM overlaps",
                   runs.result("block_settling_sph", "pressure_difference_mean"),
                   runs.result("block_settling_fvm", "pressure_difference_mean"),
                   runs.result("block_settling_sph", "pressure_difference_analytic"),
                   ref_fvm=runs.result("block_settling_fvm", "pressure_difference_analytic"), unit="Pa"))
    out.append(row("pressure_difference_fluctuation", "pressure difference: relative standard deviation",
                   "quite big (SPH); none (FVM)",
                   runs.result("block_settling_sph", "pressure_difference_fluctuation"),
                   runs.result("block_settling_fvm", "pressure_difference_fluctuation"), NA))
    # Beyond the paper: the two fixes (issue "fix the two weaknesses").
    out.append(row("velocity_oscillation", "FVM block velocity peak-to-peak / mean, transfer-grid porosity",
                   "unsmooth (FVM)", NA,
                   runs.result("block_settling_fvm", "velocity_oscillation"), NA))
    out.append(row("velocity_oscillation_smoothed", "FVM block velocity peak-to-peak / mean, smoothed porosity",
                   "target below 0.5%", NA, runs.result("block_settling_fvm_smoothed", "velocity_oscillation"), NA))
    out.append(row("settling_velocity_smoothed", "FVM block settling velocity, smoothed porosity",
                   "target within 2% of analytic", NA, runs.result("block_settling_fvm_smoothed", "settling_velocity"),
                   runs.result("block_settling_fvm_smoothed", "analytic_settling_velocity_measured"), unit="m/s"))
    with_delta = runs.result("block_settling_sph_delta", "pressure_difference_fluctuation")
    without = runs.result("block_settling_sph", "pressure_difference_fluctuation")
    ratio = without / with_delta if is_number(with_delta) and is_number(without) and with_delta > 0 else None
    out.append(row("pressure_difference_fluctuation_delta", "SPH pressure difference: relative standard deviation "
                   "with delta-SPH", "target 5x smaller than without", with_delta, NA, NA,
                   note=f"SPH {ratio:.2g}x smaller than without" if ratio else ""))
    out.append(row("pressure_difference_fluctuation_ratio", "SPH pressure difference: relative standard deviation "
                   "without delta-SPH over with it", "target at least 5", ratio if ratio else NA, NA, NA,
                   note="ratio of the two runs"))
    out.append(row("pressure_difference_delta", "SPH pressure difference mean with delta-SPH",
                   "target within 2% of analytic",
                   runs.result("block_settling_sph_delta", "pressure_difference_mean"), NA,
                   runs.result("block_settling_sph_delta", "pressure_difference_analytic"), unit="Pa"))
    out += delta_settling_rows(runs)
    return out


def delta_settling_rows(runs, name="block_settling_sph_delta"):
    """The settling numbers of the delta-SPH variant (SPH column; its own analytic values)."""
    label = " (SPH with delta-SPH)"
    return [
        row("block_superficial_density_delta", "superficial density in the middle of the block" + label, 779,
            block_superficial_density(runs, name), NA, _times(1000.0, runs.result(name, "lattice_fluid_fraction")),
            unit="kg/m^3"),
        row("bottom_pressure_init_delta", "bottom pressure after initialisation" + label, 2780,
            runs.result(name, "bottom_pressure_init"), NA, raised_hydrostatic(runs, name), unit="Pa"),
        row("bottom_pressure_increase_delta", "bottom pressure increase from the block" + label, "82 (expected 115)",
            runs.result(name, "bottom_pressure_increase_init"), NA,
            runs.result(name, "bottom_pressure_increase_expected"), unit="Pa"),
        row("time_to_bottom_delta", "block settling: time from release to the bottom wall" + label, 3.14,
            runs.result(name, "time_to_bottom"), NA, runs.result(name, "analytic_time_to_bottom_measured"), unit="s"),
        row("settling_velocity_delta", "block settling velocity (steady part)" + label,
            "about 2% off analytic (SPH eps)", runs.result(name, "settling_velocity"), NA,
            runs.result(name, "analytic_settling_velocity_measured"), unit="m/s"),
    ]


def either(runs, prefix, key):
    """The key from the SPH run of the case, else from its FVM run."""
    v = runs.result(prefix + "_sph", key)
    return v if is_number(v) else runs.result(prefix + "_fvm", key)


def _ratio(a, b):
    return a / b if is_number(a) and is_number(b) and b != 0 else (a if not is_number(a) else b)


def _times(factor, value):
    return factor * value if is_number(value) else value


def fmt(v, digits=4):
    if isinstance(v, Missing):
        return str(v)
    if v is None:
        return ""
    if isinstance(v, tuple):
        return "-".join(fmt(x, digits) for x in v)
    if isinstance(v, float):
        return f"{v:.{digits}g}" if math.isfinite(v) else "n/a (nan)"
    return str(v)


def reference(r, method):
    """(value, label) the difference column compares the method's value with."""
    ref = r["ref_" + method]
    if ref is not None:
        paper_number = ref in (r["paper"], 0.896, 0.953) and not isinstance(ref, Missing)
        return ref, "paper" if paper_number else "own analytic"
    if is_number(r["analytic"]):
        return r["analytic"], "analytic"
    return r["paper"], "paper"


def relative_difference(r, method):
    v, ref = r[method], reference(r, method)[0]
    if is_number(v) and is_number(ref) and ref != 0:
        return (v - ref) / ref
    return None


def difference(r):
    if r["note"] is not None:
        return r["note"]
    parts = []
    for method in ("sph", "fvm"):
        rel = relative_difference(r, method)
        if rel is not None:
            parts.append(f"{method.upper()} {100 * rel:+.1f}% vs {reference(r, method)[1]}")
    return ", ".join(parts)
