"""Simulation: one run (simulate), N runs in the SIMD batch (batch), the sampled controller (sampled), the
plant under a caller's torque (plant, env), linearisation (jacobian, stability, statespace) and the numpy
reference of the closed loops (reference)."""
