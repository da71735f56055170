# The Hertzian master curve (docs/hertz.md): snakemake --cores 2 hertz
# A study of the one DAG (workflow/rules/common.smk): merged onto config/config.yaml and planned in
# results/hertz/ (plan, batches, references, cases; like the regression), then results/hertz.csv,
# results/master_curve_hertz.png and the Hertz work-precision.
# SI units: youngs_modulus Pa, rho kg/m^3, diameter m, h0 m, kn Pa, gamman 1/(m s).
h0: 1.0
gravity: 9.81
timestep:
  # LIGGGHTS' scheme with Hertz: |e - e_ref| <= 0.22 / N (results/hertz_precision.json);
  # 4096 steps per Hertz contact time keep every case below 1e-4
  steps_per_contact: 4096
limit_force: false
batch_size: 400
min_batches: 2
liggghts: liggghts

groups:
  # model hertz over materials, sizes, e and two impact speeds; a stiff wall of another material
  - name: hertz_grid
    model: hertz
    youngs_modulus: [5.0e+6, 5.0e+7, 5.0e+8]
    poisson_ratio: [0.2, 0.45]
    youngs_modulus_wall: 7.0e+10
    poisson_ratio_wall: 0.3
    rho: [1000, 5000]
    diameter: [1.0e-3, 1.0e-2]
    e: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
    h0: [0.05, 1.0]
  - name: hertz_limit_force
    model: hertz
    youngs_modulus: 5.0e+7
    poisson_ratio: 0.3
    youngs_modulus_wall: 7.0e+10
    poisson_ratio_wall: 0.3
    rho: 2500
    diameter: 1.0e-3
    e: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
    limit_force: true
  # hertz/stiffness (viscoelastic): e depends on v0 through alpha ~ v0^(1/5); five speeds, two materials
  - name: hertz_stiffness_small
    model: hertz/stiffness
    kn: 5.0e+7
    gamman: {start: 0.0, stop: 1.2e+9, num: 13}
    rho: 2500
    diameter: 1.0e-3
    h0: [0.001, 0.01, 0.1, 1.0, 10.0]
  - name: hertz_stiffness_large
    model: hertz/stiffness
    kn: 5.0e+8
    gamman: {start: 0.0, stop: 2.5e+7, num: 11}
    rho: 7800
    diameter: 1.0e-2
    h0: [0.01, 1.0, 10.0]
  # the linear curve beside it, from LIGGGHTS too
  - name: linear_pi_sweep
    kappa: 1.0e+4
    rho: 2500
    diameter: 1.0e-3
    Pi: {start: 0.0, stop: 1.4, num: 29}
    timestep:
      steps_per_contact: 6144
