//! The paper's figures, built from a ship's current coefficients and from runs.
