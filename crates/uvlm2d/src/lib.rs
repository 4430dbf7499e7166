//! Non-dimensional 2D extended unsteady vortex-lattice method for hovering flapping wings.
