# The cohesion study (docs/cohesion.md): LIGGGHTS' four cohesion models (sjkr, sjkr2, easo/capillary/viscous,
# washino/capillary/viscous) through the scenes cohesion_wall and cohesion_pair (mastercurve.models.cohesion_scenes).
# snakemake --cores 2 cohesion -> results/cohesion.csv (the 32 cases of before), results/cohesion_impacts.csv,
# results/cohesion_sticking.csv, results/cohesion_convergence.csv, results/cohesion_master.csv,
# results/cohesion_collapse.csv and the figures results/cohesion_impacts.png, cohesion_master.png,
# cohesion_convergence.png.  SI units.
sphere:
  diameter_m: 0.001
  density_kg_per_m3: 2500
  youngs_Pa: 5.0e+7
  poisson: 0.3
  restitution: 0.5            # coefficientRestitution (the normal law's damping)
  characteristic_velocity_m_per_s: 1.0   # model hooke's kn is Hertz's at this speed
wall:
  youngs_Pa: 7.0e+10
  poisson: 0.3
partner_diameter_ratio: 0.7   # cohesion_pair: sphere j is this much smaller (easo moves liquid between unequal spheres)
energy_density_J_per_m3: 3.0e+5   # cohesionEnergyDensity of sjkr, sjkr2
capillary:                    # easo and washino (config keys of models.cohesion._capillary)
  surface_tension: 0.072
  contact_angle: 20.0
  contact_angle_j: 40.0
  liquid_content: 0.01
  fluid_viscosity: 1.0e-4
  min_separation_ratio: 0.01
  max_separation_ratio: 1.1
impacts:                      # e against the impact speed, LIGGGHTS against its replica and the DP5 reference
  steps_per_contact: 100
  wall:
    normal_models: [hertz]
    speeds_m_per_s: [0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5]
  pair:
    normal_models: [hooke, hertz]
    speeds_m_per_s: [0.05, 0.2, 0.5, 1.0, 2.0]
sticking:                     # the sticking speed against the cohesion energy density and e (hertz on a wall)
  models: [sjkr, sjkr2]
  energy_densities_J_per_m3: [1.0e+5, 3.0e+5, 1.0e+6]
  restitutions: [0.3, 0.5, 0.8]
  steps_per_contact: 100      # LIGGGHTS' sticking speed at this many steps per contact (search on its runs)
  speed_rtol: 1.0e-4          # to this relative width (its error there is about 5e-3)
convergence:                  # steps per contact against the relative error of LIGGGHTS' sticking speed
                              # (a case's own steps_per_contact replaces the list)
  steps_per_contact: [25, 50, 100, 200, 400]
  cases:
    - {scene: wall, model: hertz, cohesion: sjkr, steps_per_contact: [25, 50, 100, 200, 400, 800, 1600, 3200]}
    - {scene: wall, model: hertz, cohesion: sjkr2, steps_per_contact: [25, 50, 100, 200, 400, 800, 1600, 3200]}
    - {scene: wall, model: hertz, cohesion: easo/capillary/viscous}
    - {scene: pair, model: hertz, cohesion: easo/capillary/viscous}
    - {scene: pair, model: hertz, cohesion: washino/capillary/viscous}
master:                       # the cohesive master curve: e against v / v_stick for different materials
  models: [sjkr, sjkr2]
  restitutions: [0.3, 0.5, 0.8]
  speeds_over_sticking: [1.05, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0]
  materials:                  # youngs_Pa, density_kg_per_m3, diameter_m, energy_density_J_per_m3
    - [5.0e+7, 2500, 0.001, 3.0e+5]
    - [5.0e+7, 2500, 0.004, 3.0e+5]
    - [5.0e+7, 1000, 0.001, 1.0e+6]
    - [1.0e+7, 7800, 0.002, 3.0e+5]
