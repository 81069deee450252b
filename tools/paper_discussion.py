"""The report's closing discussion, generated from the table's numbers: where
laden agrees with the paper, where it does not, and the reason when the
numbers themselves show it. Sentences about missing numbers say so."""
import html

from paper_runs import is_number
from paper_table import DIAMETERS_MM, relative_difference

AGREE = 0.02  # "agrees" below 2% relative difference


def pct(x):
    return f"{100 * x:+.1f}%"


def num(x, digits=4):
    return f"{x:.{digits}g}" if is_number(x) else "n/a"


def compare(value, ref):
    if not (is_number(value) and is_number(ref)) or ref == 0:
        return None
    return (value - ref) / ref


def verdict(rel, tolerance=AGREE):
    if rel is None:
        return "cannot be compared (not run or failed)"
    return f"agrees ({pct(rel)})" if abs(rel) <= tolerance else f"differs by {pct(rel)}"


def paragraphs(table, quick):
    r = {row["id"]: row for row in table}
    out = []
    if quick:
        out.append("This is the quick tier: reduced resolution or duration (see the runs' <code>case.resolved.toml"
                   "</code>), so its numbers test that every case runs and lands near the analytic values; the "
                   "comparison with the paper's numbers belongs to the full tier.")

    # Validation tests of the SPH boundary model.
    p = r["poiseuille_l2"]["sph"]
    c = [r[f"cylinder_{k}_mean_velocity"] for k in ("cubic", "quintic")]
    cyl = [compare(x["sph"], x["analytic"]) for x in c]
    text = f"Poiseuille flow: the SPH profiles follow the series solution with a largest relative L2 error of {num(p, 3)}"
    if all(e is not None for e in cyl):
        closer = "quintic" if abs(cyl[1]) < abs(cyl[0]) else "cubic"
        text += (f". The cylinder lattice's mean velocity is {pct(cyl[0])} (cubic) and {pct(cyl[1])} (quintic) from "
                 f"Sangani and Acrivos' value; the {closer} spline is closer"
                 + (", as in the paper." if closer == "quintic" else ", unlike the paper (quintic closer to FEM)."))
    else:
        text += "; the cylinder lattice was not run."
    out.append(text)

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
        s += (f"; one-way SPH {verdict(rel)} with the analytic velocity"
              + (" (the SPH fluid at rest is not quiet enough at this resolution: its velocity noise moves a slow "
                 "sphere, docs/coupling.md)" if rel is not None and abs(rel) > 0.05 else "")
              + f", one-way FVM {verdict(relative_difference(one, 'fvm'))} with its own")
        if all(is_number(x) for x in (one["sph"], two["sph"], one["fvm"], two["fvm"])):
            ds, df = two["sph"] / one["sph"] - 1, two["fvm"] / one["fvm"] - 1
            s += f"; two-way against one-way: SPH {pct(ds)}, FVM {pct(df)}"
            if d == 8:
                s += (" (the paper: SPH slower, FVM faster; " +
                      ("the same" if ds < 0 < df else "not reproduced here") + ")")
        sentences.append(s + ".")
    out.append("Single particle sedimentation. " + " ".join(sentences))

    # Porous block flow.
    f = r["block_flow_velocity"]
    own = r["block_flow_vs_own_eps"]
    text = (f"Flow through the porous block: SPH {num(f['sph'])} m/s against the paper's 0.896 "
            f"({verdict(relative_difference(f, 'sph'), 0.03)}), FVM {num(f['fvm'])} m/s against 0.953 "
            f"({verdict(relative_difference(f, 'fvm'), 0.03)}); the analytic velocity at eps = 0.779 is "
            f"{num(f['analytic'])} m/s (paper 0.856). Against the analytic velocity at each method's own layer "
            f"fractions: SPH {verdict(relative_difference(own, 'sph'))}, FVM {verdict(relative_difference(own, 'fvm'))}"
            ".")
    if is_number(f["sph"]) and is_number(f["fvm"]):
        text += (f" The FVM flows {pct(f['fvm'] / f['sph'] - 1)} faster than the SPH (paper: +6.4%); as in the "
                 "paper, what separates the methods is their layer fluid fractions (figure 'Fluid fraction per "
                 "layer'), through the eps^-3.7 dependence of the drag.")
    out.append(text)

    # Porous block settling.
    b, inc, ttb = r["bottom_pressure_init"], r["bottom_pressure_increase"], r["time_to_bottom"]
    dp, fl, sv = r["pressure_difference"], r["pressure_difference_fluctuation"], r["settling_velocity"]
    text = (f"Porous block settling: the SPH bottom pressure after initialisation is {num(b['sph'])} Pa (paper 2780; "
            f"FVM {num(b['fvm'])} Pa). The block raises it by "
            f"{num(inc['sph'])} Pa in the SPH, against {num(inc['analytic'])} Pa expected from the raised level "
            f"(paper: 82 against 115)")
    if is_number(inc["sph"]) and is_number(inc["analytic"]):
        text += (", so laden " + ("also falls short of the raised-level value, like the paper" if inc["sph"] <
                                 0.9 * inc["analytic"] else "recovers the raised-level value, unlike the paper"))
    text += (f". Time from release to the bottom: SPH {num(ttb['sph'])} s, FVM {num(ttb['fvm'])} s, analytic (SPH "
             f"layer eps) {num(ttb['analytic'])} s, paper 3.14 s. Steady settling velocity: SPH "
             f"{verdict(relative_difference(sv, 'sph'))}, FVM {verdict(relative_difference(sv, 'fvm'))} with the "
             f"analytic velocity at the method's layer eps (paper: about 2% for the SPH). Pressure difference "
             f"between levels 1 and 2: SPH {verdict(relative_difference(dp, 'sph'), 0.05)}, FVM "
             f"{verdict(relative_difference(dp, 'fvm'), 0.05)} (paper: SPH within 5%, FVM on the line); its "
             f"relative standard deviation is {num(fl['sph'], 2)} (SPH) and {num(fl['fvm'], 2)} (FVM)")
    if is_number(fl["fvm"]) and fl["fvm"] > 0.05:
        text += (", where the paper sees no FVM fluctuation: laden's FVM level pressures spike as spheres cross "
                 "cell faces (figure 'Pressures at levels 1 and 2'), while their mean stays on the analytic value")
    text += "."
    out.append(text)
    outer, middle = r["fvm_layer_eps_outer"]["fvm"], r["fvm_layer_eps_middle"]["fvm"]
    if isinstance(outer, tuple) and isinstance(middle, tuple):
        out.append(f"FVM layer fluid fractions while settling: outer layers {outer[0]:.3f}-{outer[1]:.3f} (paper "
                   f"0.778-0.929), middle layers {middle[0]:.3f}-{middle[1]:.3f} (paper 0.776-0.788): the outer "
                   "layers jump as they cross horizontal cell faces next to the fluid above and below the block.")

    # The two fixes.
    osc, osc_s = r["velocity_oscillation"]["fvm"], r["velocity_oscillation_smoothed"]["fvm"]
    if is_number(osc_s):
        out.append(f"Smoothed FVM porosity: the block velocity oscillation is {num(100 * osc_s, 2)}% of its mean "
                   f"(transfer grid: {num(100 * osc, 2) if is_number(osc) else 'n/a'}%; target below 0.5%), and the "
                   f"settling velocity {verdict(relative_difference(r['settling_velocity_smoothed'], 'fvm'))} with "
                   "the analytic one (target 2%).")
    else:
        out.append("Smoothed FVM porosity: not run (the program does not declare the option yet, or the run's "
                   "summary has no <code>velocity_oscillation</code>).")
    fd = r["pressure_difference_fluctuation_delta"]
    if is_number(fd["sph"]):
        without = r["pressure_difference_fluctuation"]["sph"]
        text = (f"delta-SPH in the settling case: the pressure-difference fluctuation is {num(fd['sph'], 2)} ("
                + (fd["note"] if fd["note"] else f"the run without it: {without}") + "; target 5x smaller; the run "
                "without it is the paper's model with artificial viscosity 0.05, without which it "
                "fails the density guard), its mean "
                f"{verdict(relative_difference(r['pressure_difference_delta'], 'sph'))} with the analytic value "
                "(target 2%)")
        inc, sv, ttb = (r[k] for k in ("bottom_pressure_increase_delta", "settling_velocity_delta",
                                        "time_to_bottom_delta"))
        text += (f". With it the block raises the bottom pressure by {num(inc['sph'])} Pa against "
                 f"{num(inc['analytic'])} Pa expected (the paper, without: 82 against 115), its settling velocity "
                 f"{verdict(relative_difference(sv, 'sph'))} with the analytic velocity at its layer eps and reaches "
                 f"the floor after {num(ttb['sph'])} s (analytic {num(ttb['analytic'])} s).")
        out.append(text)
    else:
        out.append("delta-SPH in the settling case: not run.")
    return out


def html_section(table, quick):
    items = "".join(f"<p>{p}</p>\n" for p in paragraphs(table, quick))
    return "<h2>Discussion</h2>\n" + items


def escape(s):
    return html.escape(s)
