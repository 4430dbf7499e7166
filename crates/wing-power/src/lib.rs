//! Blade-element lift, inertial and aerodynamic power, input torque and frequency scaling of flapping wings.
