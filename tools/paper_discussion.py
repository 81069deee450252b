"""The report's closing discussion, generated from the table's numbers: where
laden agrees with the paper, where it does not, and the reason when the
numbers themselves show it. Sentences about missing numbers say so.

Every verdict ("agrees with ... within X%", "is N% above ... (outside the X%
tolerance)", "meets its target") comes from paper_verdict and one of the
tolerances of TOLERANCES, which the discussion lists with their reasons; every
verdict names the run (or method and run) it speaks of."""
import html

from paper_runs import is_number
from paper_table import DIAMETERS_MM, relative_difference
from paper_verdict import relative, signed_percent, target, tolerance_text, verdict

# name: (relative tolerance, what it judges, why this tolerance).
TOLERANCES = {
    "cylinder": (0.05, "the cylinder lattice's mean velocity against Sangani and Acrivos' value",
                 "10 particles across the 2 cm gap, plane ghost walls on a curved wall"),
    "velocity": (0.02, "terminal, settling and porous-block flow velocities against the analytic velocity at the "
                 "run's own fluid fraction",
                 "the paper reports its SPH settling velocity about 2% from the analytic one"),
    "paper_velocity": (0.03, "the porous-block flow velocity against the paper's number for the same method",
                       "half the 6.4% by which the paper's two methods differ"),
    "pressure_difference": (0.05, "the mean pressure difference between levels 1 and 2 against rho_f g dz + W / A",
                            "the paper finds its SPH within 5%"),
    "raised_level": (0.10, "the bottom pressure increase from the block against the raised-level value "
                     "rho_f g V_s / A", "about 115 Pa, 4% of the bottom pressure, read from one slab of SPH particles"),
    "fix": (0.02, "the means of the two fixes beyond the paper against their analytic values",
            "the 2% targets set for the fixes"),
}
NO_FLUCTUATION = 0.05  # relative standard deviation below which a pressure difference counts as steady
POISEUILLE_L2 = 0.03  # largest relative L2 error of the SPH module's Poiseuille test (Morris et al. 1997)
OSCILLATION_TARGET = 0.005  # smoothed FVM porosity: block velocity peak-to-peak below 0.5% of its mean
FLUCTUATION_RATIO_TARGET = 5.0  # delta-SPH: pressure-difference fluctuation at least 5x smaller


def tol(name):
    return TOLERANCES[name][0]


def pct(x):
    return signed_percent(x)


def num(x, digits=4):
    return f"{x:.{digits}g}" if is_number(x) else "n/a"


def run(name):
    return f"<code>{name}</code>"


def paragraphs(table, quick):
    r = {row["id"]: row for row in table}
    out = []
    if quick:
        out.append("This is the quick tier: reduced resolution or duration (see the runs' <code>case.resolved.toml"
                   "</code>), so its numbers test that every case runs and lands near the analytic values; the "
                   "comparison with the paper's numbers belongs to the full tier.")

    # Validation tests of the SPH boundary model.
    p = r["poiseuille_l2"]["sph"]
    text = (f"Poiseuille flow ({run('poiseuille')}): the SPH profiles follow the series solution with a largest "
            f"relative L2 error of {num(p, 3)}, which {target(p, POISEUILLE_L2, 'below', f'{POISEUILLE_L2:g}')}")
    c = {k: r[f"cylinder_{k}_mean_velocity"] for k in ("cubic", "quintic")}
    cyl = {k: relative(x["sph"], x["analytic"]) for k, x in c.items()}
    text += (". The cylinder lattice's mean velocity, against Sangani and Acrivos' value: cubic spline ("
             f"{run('cylinder_cubic')}) {verdict(cyl['cubic'], tol('cylinder'), 'it')}, quintic spline ("
             f"{run('cylinder_quintic')}) {verdict(cyl['quintic'], tol('cylinder'), 'it')}")
    if all(e is not None for e in cyl.values()):
        closer = "quintic" if abs(cyl["quintic"]) < abs(cyl["cubic"]) else "cubic"
        text += (f"; the {closer} spline is closer"
                 + (", as in the paper" if closer == "quintic" else ", unlike the paper (quintic closer to FEM)"))
    out.append(text + ".")

    # Single particle.
    sentences = []
    for d in DIAMETERS_MM:
        eps_s, eps_f = r[f"eps_d{d}"]["sph"], r[f"eps_d{d}"]["fvm"]
        in_cell = r[f"eps_in_cell_d{d}"]["fvm"]
        one, two = r[f"terminal_velocity_d{d}_oneway"], r[f"terminal_velocity_d{d}_twoway"]
        s = f"d = {d} mm: SPH eps {num(eps_s)} (paper {r[f'eps_d{d}']['paper']})"
        if is_number(eps_f) and is_number(in_cell):
            s += (f", FVM eps {eps_f:.4f} along the path and {in_cell:.4f} while inside one cell"
                  + (" (higher while the sphere straddles a face: the paper's explanation of the waving FVM curve)"
                     if eps_f > in_cell + 1e-3 else ""))
        rel = relative_difference(one, "sph")
        s += (f"; one-way SPH ({run(f'single_d{d}_oneway_sph')}) "
              f"{verdict(rel, tol('velocity'), 'the analytic terminal velocity at its eps')}"
              + (" (the SPH fluid at rest is not quiet enough at this resolution: its velocity noise moves a slow "
                 "sphere, docs/coupling.md)" if rel is not None and abs(rel) > tol("velocity") else "")
              + f", one-way FVM ({run(f'single_d{d}_oneway_fvm')}) "
              f"{verdict(relative_difference(one, 'fvm'), tol('velocity'), 'its own analytic velocity')}")
        if all(is_number(x) for x in (one["sph"], two["sph"], one["fvm"], two["fvm"])):
            ds, df = two["sph"] / one["sph"] - 1, two["fvm"] / one["fvm"] - 1
            s += (f"; two-way ({run(f'single_d{d}_twoway_sph')}, {run(f'single_d{d}_twoway_fvm')}) against one-way: "
                  f"SPH {pct(ds)}, FVM {pct(df)}")
            if d == 8:
                s += (" (the paper: SPH slower, FVM faster; " +
                      ("the same signs here" if ds < 0 < df else "not reproduced here") + ")")
        sentences.append(s + ".")
    out.append("Single particle sedimentation. " + " ".join(sentences))

    # Porous block flow.
    f = r["block_flow_velocity"]
    own = r["block_flow_vs_own_eps"]
    paper_sph, paper_fvm = "the paper's 0.896 m/s", "the paper's 0.953 m/s"
    text = (f"Flow through the porous block: SPH ({run('block_flow_sph')}) {num(f['sph'])} m/s "
            f"{verdict(relative_difference(f, 'sph'), tol('paper_velocity'), paper_sph)}, FVM "
            f"({run('block_flow_fvm')}) {num(f['fvm'])} m/s "
            f"{verdict(relative_difference(f, 'fvm'), tol('paper_velocity'), paper_fvm)}; the "
            f"analytic velocity at eps = 0.779 is {num(f['analytic'])} m/s (paper 0.856). Against the analytic "
            f"velocity at each method's own layer fractions: SPH "
            f"{verdict(relative_difference(own, 'sph'), tol('velocity'), 'it')}, FVM "
            f"{verdict(relative_difference(own, 'fvm'), tol('velocity'), 'it')}.")
    if is_number(f["sph"]) and is_number(f["fvm"]):
        text += (f" The FVM flows {pct(f['fvm'] / f['sph'] - 1)} faster than the SPH (paper: +6.4%); as in the "
                 "paper, what separates the methods is their layer fluid fractions (figure 'Fluid fraction per "
                 "layer'), through the eps^-3.7 dependence of the drag.")
    out.append(text)

    # Porous block settling.
    out.append(settling_paragraph(r))
    outer, middle = r["fvm_layer_eps_outer"]["fvm"], r["fvm_layer_eps_middle"]["fvm"]
    if isinstance(outer, tuple) and isinstance(middle, tuple):
        out.append(f"FVM layer fluid fractions while settling ({run('block_settling_fvm')}): outer layers "
                   f"{outer[0]:.3f}-{outer[1]:.3f} (paper 0.778-0.929), middle layers {middle[0]:.3f}-{middle[1]:.3f} "
                   "(paper 0.776-0.788): the outer layers jump as they cross horizontal cell faces next to the fluid "
                   "above and below the block.")
    out += fixes_paragraphs(r)
    out.append(tolerances_paragraph())
    return out


def raised_level(inc, name):
    """The bottom pressure increase of one SPH run against the raised-level value."""
    return (f"in {name} the block raises the bottom pressure by {num(inc['sph'])} Pa, which "
            + verdict(relative(inc['sph'], inc['analytic']), tol('raised_level'),
                      f"the raised-level value of {num(inc['analytic'])} Pa"))


def settling_paragraph(r):
    b, inc, ttb = r["bottom_pressure_init"], r["bottom_pressure_increase"], r["time_to_bottom"]
    dp, fl, sv = r["pressure_difference"], r["pressure_difference_fluctuation"], r["settling_velocity"]
    sph, fvm = f"SPH ({run('block_settling_sph')}, the paper's model)", f"FVM ({run('block_settling_fvm')})"
    text = (f"Porous block settling: the SPH bottom pressure after initialisation is {num(b['sph'])} Pa (paper 2780; "
            f"FVM {num(b['fvm'])} Pa); "
            + raised_level(inc, f"the SPH run with the paper's model ({run('block_settling_sph')})")
            + "; the paper's 82 Pa " + verdict(relative(82.0, 115.0), tol('raised_level'), "its 115 Pa"))
    text += (f". Time from release to the bottom: SPH {num(ttb['sph'])} s, FVM {num(ttb['fvm'])} s, analytic (SPH "
             f"layer eps) {num(ttb['analytic'])} s, paper 3.14 s. Steady settling velocity: {sph} "
             f"{verdict(relative_difference(sv, 'sph'), tol('velocity'), 'the analytic velocity at its layer eps')}"
             f", {fvm} {verdict(relative_difference(sv, 'fvm'), tol('velocity'), 'its own analytic velocity')}; "
             f"the paper: about 2% for the SPH. Mean pressure difference between levels 1 and 2: {sph} "
             f"{verdict(relative_difference(dp, 'sph'), tol('pressure_difference'), 'the analytic value')}, {fvm} "
             f"{verdict(relative_difference(dp, 'fvm'), tol('pressure_difference'), 'its own analytic value')}; the "
             f"paper: SPH within 5%, FVM on the line. Its relative standard deviation is {num(fl['sph'], 2)} (SPH) "
             f"and {num(fl['fvm'], 2)} (FVM)")
    if is_number(fl["fvm"]) and fl["fvm"] > NO_FLUCTUATION:
        text += (f", where the paper sees no FVM fluctuation (here above the {tolerance_text(NO_FLUCTUATION)} below "
                 "which it would count as none): laden's FVM level pressures spike as spheres cross cell faces "
                 "(figure 'Pressures at levels 1 and 2', lower panel)")
    return text + "."


def fixes_paragraphs(r):
    out = []
    osc, osc_s = r["velocity_oscillation"]["fvm"], r["velocity_oscillation_smoothed"]["fvm"]
    if is_number(osc_s):
        out.append(f"Smoothed FVM porosity ({run('block_settling_fvm_smoothed')}): the block velocity oscillation "
                   f"is {num(100 * osc_s, 2)}% of its mean (transfer grid, {run('block_settling_fvm')}: "
                   f"{num(100 * osc, 2) if is_number(osc) else 'n/a'}%), which "
                   f"{target(osc_s, OSCILLATION_TARGET, 'below', tolerance_text(OSCILLATION_TARGET))}, and its "
                   "settling velocity " + verdict(relative_difference(r['settling_velocity_smoothed'], 'fvm'), tol('fix'),
                                                  'the analytic one') + ".")
    else:
        out.append("Smoothed FVM porosity: not run (the program does not declare the option yet, or the run's "
                   "summary has no <code>velocity_oscillation</code>).")
    fd = r["pressure_difference_fluctuation_delta"]
    ratio = r["pressure_difference_fluctuation_ratio"]["sph"]
    if not is_number(fd["sph"]):
        out.append("delta-SPH in the settling case: not run.")
        return out
    name = f"the delta-SPH run ({run('block_settling_sph_delta')})"
    text = (f"delta-SPH in the settling case: in {name} the pressure-difference fluctuation is {num(fd['sph'], 2)}, "
            f"{num(ratio, 2)} times smaller than in the run with the paper's model ({run('block_settling_sph')}, "
            "artificial viscosity 0.05, without which it fails the density guard), which "
            f"{target(ratio, FLUCTUATION_RATIO_TARGET, 'above', f'{FLUCTUATION_RATIO_TARGET:g} times')}; its mean "
            f"{verdict(relative_difference(r['pressure_difference_delta'], 'sph'), tol('fix'), 'the analytic value')}")
    inc, sv, ttb = (r[k] for k in ("bottom_pressure_increase_delta", "settling_velocity_delta", "time_to_bottom_delta"))
    text += (". Also " + raised_level(inc, name) + "; its settling velocity "
             f"{verdict(relative_difference(sv, 'sph'), tol('velocity'), 'the analytic velocity at its layer eps')} "
             f"and it reaches the floor after {num(ttb['sph'])} s (analytic {num(ttb['analytic'])} s).")
    out.append(text)
    return out


def tolerances_paragraph():
    items = "; ".join(f"{what}, {tolerance_text(t)} ({why})" for t, what, why in TOLERANCES.values())
    return ("Tolerances of the verdicts above (relative difference; \"agrees\" means within it): " + items
            + f". Targets: a pressure-difference relative standard deviation below {tolerance_text(NO_FLUCTUATION)}"
            f" counts as steady; the Poiseuille L2 error below {POISEUILLE_L2:g}; the smoothed FVM oscillation below "
            f"{tolerance_text(OSCILLATION_TARGET)}; delta-SPH's fluctuation at least "
            f"{FLUCTUATION_RATIO_TARGET:g} times smaller.")


def html_section(table, quick):
    items = "".join(f"<p>{p}</p>\n" for p in paragraphs(table, quick))
    return "<h2>Discussion</h2>\n" + items


def escape(s):
    return html.escape(s)
