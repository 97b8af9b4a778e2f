"""The elasticity heat map: every coefficient moved by -10 % and +10 %, the elasticity
of every characteristic of the 20/20 zigzag (CSRS). Shows the 25 coefficients with the
largest effect; writes heat_map.png (or the path given)."""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import quadrant  # noqa: E402

ship = quadrant.Ship.bundled("tanker")
result = quadrant.sensitivity(ship, condition="csrs", maneuver="zigzag:20/20", percent=10.0)
matrix = result["matrix"]
rows = np.array(result["row_labels"])
columns = result["column_labels"]

strongest = np.argsort(-np.nanmax(np.abs(matrix), axis=1))[:25]
shown = matrix[strongest]
limit = np.nanmax(np.abs(shown))

fig, ax = plt.subplots(figsize=(12.8, 8.0), dpi=100)
image = ax.imshow(shown, cmap="RdBu_r", vmin=-limit, vmax=limit, aspect="auto")
ax.set_xticks(range(len(columns)), columns, rotation=45, ha="right")
ax.set_yticks(range(len(strongest)), rows[strongest])
fig.colorbar(image, ax=ax, label="elasticity (% change per % change)")
ax.set_title(f"{ship.name}, CSRS, zigzag 20/20: elasticities at ±10 %")
fig.tight_layout()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "heat_map.png")
