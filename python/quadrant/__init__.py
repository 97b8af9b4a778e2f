"""Quadrant from Python: the four-quadrant ship maneuvering core (Oltmann and Sharma
1984) with NumPy arrays. The numbers are those of the ``quadrant`` command line: the
same library functions compute them. See docs/python.md."""

from ._quadrant import (
    CoefficientError,
    QuadrantError,
    Run,
    Ship,
    ShipFileError,
    SimulationError,
    SpecError,
    ValidateError,
    montecarlo,
    run,
    sensitivity,
    spp,
    trials,
    validate,
)

__all__ = [
    "CoefficientError",
    "QuadrantError",
    "Run",
    "Ship",
    "ShipFileError",
    "SimulationError",
    "SpecError",
    "ValidateError",
    "montecarlo",
    "run",
    "sensitivity",
    "spp",
    "trials",
    "validate",
]
