maic: 1
name: stiffness-study
doc: >
  Does the coating prediction depend on the DEM's spring stiffness (issue 8, docs/errata.md I40)? The
  end-to-end chain of workflows/maic_pmma_alumina.yaml (16 magnets and 400 PMMA hosts in an
  eighth of the thesis's box, 50 ms of settling, 50 ms of field) with Hertz-Mindlin contacts at
  three stiffnesses spanning a factor of 100 (Young's moduli 5, 50 and 500 MPa for every species
  and the walls: stiffness_scale 1, 10, 100), each with the time step it needs (automatic:
  collision time / 25). The adhesion and the contact-area coating time take the load of each
  collision either from the DEM (force_from: dem, as the thesis) or rebuilt from its impact
  speed by Hertz impact with real PMMA (force_from: hertz_impact). Expected: the impact speeds
  and the hertz_impact predictions change little across the factor of 100, the dem-force
  predictions a lot. Results in docs/reproduction.md ("Stiffness study"). About a minute on 2
  cores.
  Run: maic run workflows/stiffness_study.yaml -o out-stiffness
seed: 1
# The particles, defined once for every node (docs/writing-workflows.md, "Particles and
# materials"): the DEM's species of the same names take their radius and density from here, the
# adhesion its guest and host, the coating models the host's material and the sizes.
particles:
  host: {material: pmma, radius: 100 um}
  guest: {material: alumina, radius: 100 nm}
  magnet: {material: magnet, radius: 1.18 mm}
nodes:
  sticking:
    plugin: md.critical_velocity
    params: {molecules: 55, seeds: 1, tolerance: 0.2}
    sweep:
      offset: [0, 0.5]

  device:
    plugin: dem.device
    params:
      box: {x: 1.25 cm, y: 1.25 cm, z: 3 cm}
      species:
        - {name: magnet, count: 16, dipole_moment: 0.26 emu,
           youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.8, friction: 0.5}
        - {name: host, count: 400,
           youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.8, friction: 0.5}
      contact_model: hertz_mindlin
      wall_youngs_modulus: 5 MPa
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      current: 5 A
      frequency: 60 Hz
      insert_height: 1 cm
      settle: 50 ms
      duration: 50 ms
      time_step: 0          # automatic: collision time / 25 of the stiffest pair at 1 m/s
      stats_window: 50 ms
    sweep:
      stiffness_scale: [1, 10, 100]

  adhesion:
    plugin: impact.guest_host
    foreach: device
    sweep:
      force_from: [dem, hertz_impact]
    inputs: {collisions: device.collisions}

  coating_time:
    plugin: coating.contact_area_time
    foreach: device
    sweep:
      force_from: [dem, hertz_impact]
    inputs: {collisions: device.collisions}

  quality:
    plugin: coating.alonso_quality
    foreach: adhesion
    params:
      theory: md
      times: [1 min, 10 min, 1 h]
    inputs:
      collisions: device.collisions
      bonds: adhesion.bonds
      critical_velocity: sticking.critical_velocity

  kinetic:
    plugin: coating.kinetic_time
    foreach: device
    inputs: {collisions: device.collisions, granular_state: device.granular_state}
