//! Sobol-sequence manufacturing-tolerance analysis and robustness statistics.
