# Tiny config for tests/e2e/test_laws_liggghts.py: every law of the registry through the real
# LIGGGHTS.  model hertz at two sizes, three e and two impact speeds (a wall of another
# material), both contact-end criteria; hertz/stiffness at two speeds; model hooke at two e and
# both criteria; hooke/stiffness at three Pi.
h0: 1.0
timestep:
  steps_per_contact: 1024
groups:
  - name: hertz
    model: hertz
    youngs_modulus: 5.0e+7
    poisson_ratio: 0.3
    youngs_modulus_wall: 7.0e+10
    poisson_ratio_wall: 0.3
    rho: 2500
    diameter: [1.0e-3, 1.0e-2]
    e: [0.2, 0.5, 0.9]
    h0: [0.05, 1.0]
  - name: hertz_limit_force
    model: hertz
    youngs_modulus: 5.0e+7
    poisson_ratio: 0.3
    youngs_modulus_wall: 7.0e+10
    poisson_ratio_wall: 0.3
    rho: 2500
    diameter: 1.0e-3
    e: [0.3, 0.8]
    limit_force: true
  - name: hertz_stiffness
    model: hertz/stiffness
    kn: 5.0e+7
    gamman: [0.0, 6.0e+8]
    rho: 2500
    diameter: 1.0e-3
    h0: [0.01, 1.0]
  - name: hooke
    model: hooke
    youngs_modulus: 5.0e+7
    poisson_ratio: 0.3
    youngs_modulus_wall: 7.0e+10
    poisson_ratio_wall: 0.3
    characteristic_velocity: 1.0
    rho: 2500
    diameter: 1.0e-3
    e: [0.3, 0.8]
  - name: hooke_limit_force
    model: hooke
    youngs_modulus: 5.0e+7
    poisson_ratio: 0.3
    youngs_modulus_wall: 7.0e+10
    poisson_ratio_wall: 0.3
    characteristic_velocity: 1.0
    rho: 2500
    diameter: 1.0e-3
    e: [0.3, 0.8]
    limit_force: true
  - name: linear
    kappa: 1.0e+4
    rho: 2500
    diameter: 1.0e-3
    Pi: [0.0, 0.3, 0.9]
