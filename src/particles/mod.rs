//! Particle storage and the filling of a scene with particles.
