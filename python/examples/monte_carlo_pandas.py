"""A Monte Carlo study with pandas: 200 draws of the hydrodynamic coefficients (normal,
sigma 5 %), the 35 deg turning circle (CSRS) of each; the spread of the
characteristics and the coefficients most correlated with the tactical diameter."""

import pandas as pd

import quadrant

ship = quadrant.Ship.bundled("tanker")
study = quadrant.montecarlo(
    ship, condition="csrs", maneuver="turning:35", samples=200, spread_percent=5.0, seed=1
)
draws = pd.DataFrame(study["draws"], columns=study["coefficients"])
values = pd.DataFrame(study["values"], columns=study["characteristics"])

print("nominal run:", {k: round(v, 2) for k, v in study["nominal"].items() if v is not None})
print(f"{values['tactical_diameter_m'].notna().sum()} of {len(values)} samples reach the tactical diameter")
print(values[["tactical_diameter_m", "advance_m", "t90_s"]].describe().round(2))
# Spearman's rank correlation: Pearson's on the ranks (no SciPy needed).
correlation = draws.rank().corrwith(values["tactical_diameter_m"].abs().rank())
print("rank correlation with |tactical diameter|, strongest first:")
print(correlation.dropna().sort_values(key=abs, ascending=False).head(8).round(3))
