//! Constrained single- and multi-objective search with indicators and test problems.
