# Config for tests/e2e/test_robust_interrupt.py: 1408 contact cases in 3 batches,
# each batch about 2 s of LIGGGHTS on this machine, so a kill can land inside one.
timestep:
  steps_per_contact: 1024
batch_size: 470
sweep_groups: []
groups:
  - name: grid
    kappa: {start: 1.0e+3, stop: 1.0e+5, num: 4, spacing: log}
    rho: {start: 500, stop: 5000, num: 4, spacing: log}
    diameter: {start: 1.0e-4, stop: 1.0e-2, num: 4, spacing: log}
    Pi: {start: 0.0, stop: 1.05, num: 22}
