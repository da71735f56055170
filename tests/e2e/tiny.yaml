# Tiny config for the end-to-end test: the grid's corners, a few Pi, one full drop.
h0: 1.0
timestep:
  steps_per_contact: 512
sweep_groups: [corners]
groups:
  - name: corners
    kappa: [1.0e+3, 1.0e+5]
    rho: [500, 5000]
    diameter: [1.0e-4, 1.0e-2]
    Pi: [0.0, 0.2, 0.5, 0.9, 1.2, 2.0]
  - name: full_drop
    kappa: 1000
    rho: 1000
    diameter: 0.01
    Pi: [0.3]
    full_drop: true
