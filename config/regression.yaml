# Regression config (issue 6, docs/regression.md): a moderate grid over the paper's
# ranges (Lim 2008: kappa 1e3-1e5 N/m, rho 500-5000 kg/m^3, D 1e-4-1e-2 m),
# Pi evenly from 0 to 1 (the range of eq 11 and of our fit), contact scene only.
# Every setting is explicit so that the golden does not move with config/config.yaml's
# defaults.  SI units.  Run with: snakemake --cores 2 regression
h0: 1.0
gravity: 9.81
timestep:
  steps_per_contact: 2048
limit_force: false
batch_size: 2000
dt_bin_ratio: 1.0  # every case at exactly t_c / steps_per_contact, as the tolerances assume
min_batches: 2
liggghts: liggghts
sweep_groups: []

groups:
  - name: regression
    kappa: {start: 1.0e+3, stop: 1.0e+5, num: 3, spacing: log}
    rho: {start: 500, stop: 5000, num: 3, spacing: log}
    diameter: {start: 1.0e-4, stop: 1.0e-2, num: 3, spacing: log}
    Pi: {start: 0.0, stop: 1.0, num: 21}
