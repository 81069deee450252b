"""Terminal velocity of the paper's single sphere against its diameter: five
runs of cases/paper/single_particle.toml in the FVM fluid, each with another
solids.diameter, plotted against the drag law's own terminal velocity (the
analysis's analytic_terminal_velocity, eq:vel_terminal_calc of the paper).
Writes out/sweep/d<diameter>/ and terminal_velocity.png (in the folder run from).

    PYTHONPATH=build/python python3 python/examples/terminal_velocity_sweep.py
"""
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import laden  # noqa: E402

case = Path(__file__).resolve().parents[2] / "cases/paper/single_particle.toml"

# The README's five lines:
d = [0.002, 0.003, 0.004, 0.006, 0.008]
runs = [laden.run(case, set={"fluid.method": "fvm", "solids.diameter": x}, out=f"out/sweep/d{x}") for x in d]
plt.plot(d, [r.results["terminal_velocity"] for r in runs], "o-", label="laden, FVM-DEM")
plt.plot(d, [r.results["analytic_terminal_velocity"] for r in runs], "k--", label="drag law (Di Felice)")
plt.xlabel("diameter (m)"), plt.ylabel("terminal velocity (m/s)"), plt.legend(), plt.savefig("terminal_velocity.png")

for x, r in zip(d, runs):
    print(f"d = {x * 1e3:.0f} mm: {r.results['terminal_velocity']:.5f} m/s, drag law "
          f"{r.results['analytic_terminal_velocity']:.5f} m/s ({100 * r.results['relative_error']:+.1f} %)")
