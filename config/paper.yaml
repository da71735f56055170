# The paper's grid (Lim 2008): kappa 1e3-1e5 N/m, rho 500-5000 kg/m^3, D 1e-4-1e-2 m,
# 11 x 10 x 11 materials x 16 values of Pi = 19,360 cases (the paper had 19,145),
# plus its three sweeps (Fig. 1). Use with: snakemake --cores 2 --configfile config/paper.yaml
batch_size: 4000
groups:
  - name: grid
    kappa: {start: 1.0e+3, stop: 1.0e+5, num: 11, spacing: log}
    rho: {start: 500, stop: 5000, num: 10, spacing: log}
    diameter: {start: 1.0e-4, stop: 1.0e-2, num: 11, spacing: log}
    Pi: {start: 0.0, stop: 1.5, num: 16}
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
