"""A 10 000-sample study spread over processes with concurrent.futures: each sample the
tanker with k_LR and the hull-lifting coefficient c' drawn (normal, sigma 5 %), its 35
deg turning circle (CPRS). Ships pickle, so workers need no special code. Runs the
first samples on one worker and then all of them on every core, and prints both rates.

    python process_pool.py [SAMPLES]
"""

import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

import quadrant


def diameter(ship):
    run = quadrant.run(ship, condition="cprs", maneuver="turning:35")
    return abs(run.characteristics["tactical_diameter_m"])


def study(ships, workers):
    start = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers) as pool:
        result = list(pool.map(diameter, ships, chunksize=max(1, len(ships) // (8 * workers))))
    return np.array(result), time.perf_counter() - start


def main():
    samples = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    rng = np.random.default_rng(1)
    tanker = quadrant.Ship.bundled("tanker")
    k_lr, c_prime = tanker["rudder.k_LR"], tanker["hull_lifting.c_prime"]
    ships = [
        tanker.with_(**{
            "rudder.k_LR": k_lr * (1 + 0.05 * rng.standard_normal()),
            "hull_lifting.c_prime": c_prime * (1 + 0.05 * rng.standard_normal()),
        })
        for _ in range(samples)
    ]
    cores = os.cpu_count() or 1
    probe = ships[: max(1, samples // 10)]
    _, one_s = study(probe, 1)
    diameters, all_s = study(ships, cores)
    print(f"1 worker:  {len(probe) / one_s:8.1f} runs/s ({len(probe)} runs)")
    print(f"{cores} workers: {samples / all_s:8.1f} runs/s ({samples} runs), "
          f"{(samples / all_s) / (len(probe) / one_s):.2f} x")
    print(f"tactical diameter: mean {diameters.mean():.1f} m, sd {diameters.std():.1f} m, "
          f"5-95 % {np.percentile(diameters, 5):.1f} to {np.percentile(diameters, 95):.1f} m")


if __name__ == "__main__":
    main()
