# Default config: a small grid spanning the paper's ranges (its corners included),
# a Pi sweep from 0 to past critical damping, the paper's three sweeps (Fig. 1),
# and a few full 1 m drops that check the touching-start shortcut.
# SI units: kappa N/m, rho kg/m^3, diameter m, eta N s/m, h0 m.
h0: 1.0
gravity: 9.81
# timestep: {steps_per_contact: 6144} is the default (mastercurve.pipeline.plan.DEFAULT_STEPS_PER_CONTACT,
# chosen by the precision study, docs/accuracy.md "Choosing the time step"). It is left to the planner so
# that a --configfile can set either steps_per_contact or dt_s (s) without the two being merged.
limit_force: false
batch_size: 2000
min_batches: 2
liggghts: liggghts
sweep_groups: [fig1a_diameter, fig1b_kappa, fig1c_rho]

groups:
  - name: grid
    kappa: {start: 1.0e+3, stop: 1.0e+5, num: 3, spacing: log}
    rho: {start: 500, stop: 5000, num: 3, spacing: log}
    diameter: {start: 1.0e-4, stop: 1.0e-2, num: 3, spacing: log}
    Pi: {start: 0.0, stop: 1.0, num: 11}
  - name: pi_sweep
    kappa: 1.0e+4
    rho: 2500
    diameter: 1.0e-3
    Pi: {start: 0.0, stop: 1.6, num: 81}
  - name: fig1a_diameter
    kappa: 5000
    rho: 1000
    diameter: [0.002, 0.004, 0.006, 0.008, 0.010]
    eta: {start: 0.0, stop: 1.5, num: 31}
  - name: fig1b_kappa
    kappa: [2000, 4000, 6000, 8000, 10000]
    rho: 2500
    diameter: 0.001
    eta: {start: 0.0, stop: 0.3, num: 31}
  - name: fig1c_rho
    kappa: 1000
    rho: [1000, 2000, 3000, 4000, 5000]
    diameter: 0.003
    eta: {start: 0.0, stop: 0.5, num: 26}
  - name: full_drop
    kappa: 1000
    rho: 1000
    diameter: 0.01
    Pi: [0.0, 0.3, 0.6]
    full_drop: true
  - name: pi_sweep_limit_force
    kappa: 1.0e+4
    rho: 2500
    diameter: 1.0e-3
    Pi: {start: 0.0, stop: 3.0, num: 31}
    limit_force: true
