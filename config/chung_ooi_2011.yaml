# Chung & Ooi (2011), Granular Matter 13:643-656, doi:10.1007/s10035-011-0277-0:
# the eight impact-level benchmark tests.  SI units.
#
# The paper itself was not reachable from this machine.  Every value below is taken
# from a public implementation that states it transcribes the paper, named in
# `source` (path and repository); values two implementations give alike are marked
# `agree`.  Nothing here is invented: a value no source gave is null.  Check against
# the paper's Tables 1-2 before publishing figures.
#
# Sources
#   yade:   Yade's Test1.py-Test4.py, headed "Benchmarks from Chung and Ooi (2011)" (2023, V. Angelidakis,
#           B. Chareyre, R. Caulk), added by https://gitlab.com/yade-dev/trunk/-/merge_requests/933
#           (tests 5-8 listed as still to do in https://gitlab.com/yade-dev/trunk/-/issues/299).
#           Yade models the rigid plane with E_wall = 1000 E_sphere; here the rigid plane is
#           LIGGGHTS' wall type with 1e30 Pa (mastercurve.physics.verlet3d.RIGID_WALL_YOUNGS_PA).
#   kratos: github.com/KratosMultiphysics/Kratos, applications/DEMApplication/python_scripts/
#           Chung_Ooi_class.py (speeds, radii, mu and e of the post-processing).
#   pysph:  a PySPH DEM example headed "This is test five" (cites doi:10.1007/s10035-011-0277-0); found by
#           content search, its repository path was not resolved.

tests:
  1:
    title: "elastic normal impact of two identical spheres"
    radius_m: 0.010                # yade
    speed_m_per_s: 10.0            # each sphere, towards the other; yade, kratos: agree
    restitution: 1.0
    friction: 0.35                 # yade (frictionAngle = atan(0.35))
    materials:
      glass: {youngs_Pa: 4.8e10, poisson: 0.20, density_kg_per_m3: 2800}      # yade
      limestone: {youngs_Pa: 2.0e10, poisson: 0.25, density_kg_per_m3: 2500}  # yade
    source: [yade Test1.py, kratos Benchmark1]
  2:
    title: "elastic normal impact of a sphere with a rigid plane"
    radius_m: 0.10                 # yade
    speed_m_per_s: 0.2             # yade, kratos: agree
    restitution: 1.0
    friction: 0.0
    materials:
      aluminium_alloy: {youngs_Pa: 7.0e10, poisson: 0.30, density_kg_per_m3: 2699}   # yade
      magnesium_alloy: {youngs_Pa: 4.0e10, poisson: 0.35, density_kg_per_m3: 1800}   # yade
    source: [yade Test2.py, kratos Benchmark2]
  3:
    title: "normal impact of a sphere with a rigid plane, restitution varied"
    radius_m: 0.0025               # yade
    speed_m_per_s: 3.9             # yade
    restitution: [0.2, 0.4, 0.6, 0.8, 1.0]   # yade's options (kratos sweeps 0 to 1 in 6 points)
    friction: 0.0
    materials:
      aluminium_oxide: {youngs_Pa: 3.8e11, poisson: 0.23, density_kg_per_m3: 4000}  # yade
      cast_iron: {youngs_Pa: 1.0e11, poisson: 0.25, density_kg_per_m3: 7000}        # yade
    source: [yade Test3.py, kratos Benchmark3]
  4:
    title: "oblique impact on a rigid plane, constant speed, incidence 5-85 deg"
    radius_m: 0.0025               # yade, kratos: agree
    speed_m_per_s: 3.9             # yade, kratos: agree
    incidence_deg: [5, 85]         # range; yade runs 5..85, kratos 17 points over (0, 90)
    restitution: 0.98              # yade's en for test 4
    friction: 0.092                # yade (frictionAngle = atan(0.092))
    initial_spin_rad_per_s: 0.0
    materials:
      aluminium_oxide: {youngs_Pa: 3.8e11, poisson: 0.23, density_kg_per_m3: 4000}  # yade
      aluminium_alloy: {youngs_Pa: 7.0e10, poisson: 0.33, density_kg_per_m3: 2700}  # yade
    source: [yade Test4.py, kratos Benchmark4]
  5:
    title: "oblique impact on a rigid plane, constant normal speed, tangential speed varied"
    radius_m: 1.0e-5               # pysph (kratos' dt 3.3e-10 s and run 5e-7 s imply a sphere this small)
    normal_speed_m_per_s: 5.0      # pysph
    tangential_speed_m_per_s: [0.1, 0.3, 0.5, 1.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 50.0, 70.0]  # pysph
    restitution: 1.0               # pysph
    friction: 0.3                  # pysph
    materials:
      steel: {youngs_Pa: 2.08e11, poisson: 0.30, density_kg_per_m3: 7850}       # pysph
      polyethylene: {youngs_Pa: 1.0e9, poisson: 0.40, density_kg_per_m3: 1400}  # pysph
    normalised_axes: "V_st / (mu V_cn) against V'_st / (mu V'_cn) and r w' / (mu V_cn)"  # pysph, kratos
    source: [pysph test five, kratos Benchmark5]
  6:
    title: "spin only: constant normal speed, initial spin varied, on a rigid plane"
    radius_m: 0.1                  # kratos
    normal_speed_m_per_s: 0.2      # kratos
    initial_spin: "contact-point speed -v_n tan(theta), theta over (0, 90) deg, no centre tangential speed"  # kratos
    restitution: 0.5               # kratos (post-processing)
    friction: 0.4                  # kratos (post-processing)
    materials:
      aluminium_alloy: null        # named by kratos' plot legend; values not in the sources read
      nylon: null
    source: [kratos Benchmark6]
  7:
    title: "two identical spheres with equal and opposite spins"
    radius_m: 0.1                  # kratos
    normal_speed_m_per_s: 0.2      # each sphere; kratos
    initial_spin: "+-(v_n / r) tan(theta), theta over (0, 90) deg"  # kratos
    friction: 0.4                  # kratos (post-processing)
    restitution: null
    materials: null
    source: [kratos Benchmark7]
  8:
    title: "a small sphere hitting a large, heavy one"
    radius_m: null
    materials: null
    source: []                     # not found in the sources read

# How `snakemake --cores 2 oblique` runs the tests (mastercurve.studies.chung_ooi).  Each test runs
# on LIGGGHTS' `model hertz tangential history` (Chung & Ooi's tests are Hertz-Mindlin) under each
# setting below, on the rigid plane (wall type with youngsModulus 1e30 Pa: Y* and G* of a rigid
# plane to the last bit, mastercurve.physics.verlet3d.RIGID_WALL_YOUNGS_PA).
run:
  model: hertz
  tangential: history
  steps_per_contact: 1000          # per Hertz contact time at the group's fastest normal speed
  batches: 2                       # LIGGGHTS processes (the machine has 2 cores)
  settings:                        # LIGGGHTS' switches (docs/friction3d.md, behaviours (a) and (b))
    defaults: {tangential_damping: true, limit_force: false}     # what a deck gets without the keywords
    textbook: {tangential_damping: false, limit_force: true}     # remove (a) and (b)
  test4:
    incidence_deg: {start: 5, stop: 85, step: 5}
  test6:
    incidence_deg: {start: 5, stop: 85, step: 5}
    # test 6's material values are not in the sources read (see above); the run uses test 2's
    # aluminium alloy (yade Test2.py).  In the rigid limit the normalised axes do not depend on it.
    material_from_test: 2
    material: aluminium_alloy
