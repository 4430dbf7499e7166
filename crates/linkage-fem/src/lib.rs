//! Quasi-static truss-element FEM simulator for one-DOF planar linkages: output motion, mechanical advantage and force transmissivity.
