"""A coefficient sweep of one's own: the tanker's 35 deg turning circle (CPRS) with the
rudder's lift growth k_LR from half to twice its value. Prints a table; writes
sweep.png (or the path given)."""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import quadrant  # noqa: E402

ship = quadrant.Ship.bundled("tanker")
nominal = ship["rudder.k_LR"]
factors = np.linspace(0.5, 2.0, 13)
diameters = []
print(f"{'k_LR':>8} {'tactical diameter (m)':>22} {'advance (m)':>12}")
for factor in factors:
    edited = ship.with_(**{"rudder.k_LR": nominal * factor})
    c = quadrant.run(edited, condition="cprs", maneuver="turning:35").characteristics
    diameters.append(abs(c["tactical_diameter_m"]))
    print(f"{nominal * factor:8.3f} {diameters[-1]:22.1f} {c['advance_m']:12.1f}")

fig, ax = plt.subplots(figsize=(12.8, 8.0), dpi=100)
ax.plot(factors * nominal, diameters, marker="o")
ax.axvline(nominal, color="grey", linestyle=":", label=f"tanker's k_LR = {nominal}")
ax.set_xlabel("k_LR (-)")
ax.set_ylabel("tactical diameter (m)")
ax.set_title(f"{ship.name}, CPRS, 35 deg turn: tactical diameter against k_LR")
ax.legend()
ax.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "sweep.png")
