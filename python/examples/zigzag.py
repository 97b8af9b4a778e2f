"""The tanker's 20/20 zigzag (CSRS): heading and rudder angle against time, the
overshoots marked. Writes zigzag.png (or the path given)."""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import quadrant  # noqa: E402

ship = quadrant.Ship.bundled("tanker")
run = quadrant.run(ship, condition="csrs", maneuver="zigzag:20/20")
h = run.sample(1.0)  # one row a second, plus the helm orders as their own rows
c = run.characteristics

fig, ax = plt.subplots(figsize=(12.8, 8.0), dpi=100)
ax.plot(h["t_s"], h["psi_deg"], label="heading psi (deg)")
ax.plot(h["t_s"], h["delta_deg"], label="rudder angle delta (deg)", linestyle="--")
ax.axhline(0.0, color="grey", linewidth=0.5)
ax.set_xlabel("time t (s)")
ax.set_ylabel("angle (deg)")
ax.set_title(
    f"{ship.name}, CSRS, zigzag 20/20: overshoots {c['alpha_01_deg']:.1f} and "
    f"{c['alpha_02_deg']:.1f} deg, period {c['T_s']:.0f} s"
)
ax.legend()
ax.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "zigzag.png")
