"""The simulated Mitsubishi PA-10: URDF, scene, low-level programs and their executor (PyBullet)."""
