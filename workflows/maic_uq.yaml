maic: 1
name: maic-uq
doc: >
  Uncertainty and sensitivity of the main job's coating prediction (workflows/maic_pmma_alumina.yaml,
  the same nodes and settings; docs/uncertainty.md has the result): a Saltelli design over 10
  uncertain inputs in four nodes and two materials, with the DEM's seed among them so that its
  noise gets its own share. The outputs: the time to 50 % coverage with its 90 % band
  (t_stats), the band of theta(t) (theta_band) and the inputs ranked by their Sobol indices
  (t_sobol). Repeated design points are not rerun: the DEM sees 3 of the 10 inputs and runs
  N (3 + 2) = 160 times of the 384 points.
  Run: maic run workflows/maic_uq.yaml -o out (about 10 minutes on 2 cores).
seed: 1
# The inputs and the ranges given to them (each a stated choice; docs/uncertainty.md):
sample:
  design: saltelli
  points: 32
  params:
    # Thesis Table 3.1 gives PMMA's yield stress as 5-15 MPa (the library keeps 15 MPa).
    materials.pmma.yield_stress: {uniform: [5 MPa, 15 MPa]}
    # Surface energies: +-20 % around the library's values (sources differ by tens of percent).
    materials.pmma.surface_energy_dispersive: {uniform: [28.7 mJ/m^2, 43.1 mJ/m^2]}
    materials.alumina.surface_energy_dispersive: {uniform: [80 mJ/m^2, 120 mJ/m^2]}
    # Hamaker constant of alumina: a factor 1.3 either way (geometric), cut at a factor 2.
    materials.alumina.hamaker: {lognormal: {median: 14e-20 J, gsd: 1.3, truncate: [7e-20 J, 28e-20 J]}}
    # The DEM's host contact: chosen, not measured (the thesis gives no measured value).
    device.species.host.restitution: {uniform: [0.7, 0.9]}
    device.species.host.friction: {uniform: [0.3, 0.7]}
    # The DEM's stochastic insertion and dynamics.
    device.seed: {uniform: [1, 100000]}
    # The guest dose: a monolayer +-20 % (weighing and loss to the walls).
    coverage.dose: {uniform: [0.8, 1.2]}
    # The sticking law's calibration (docs/sticking.md): ln(prefactor) with its standard error,
    # the exponent with its standard error (cut at 2 sd).
    sticking.prefactor: {lognormal: {median: 0.960398, gsd: 1.2101}}
    sticking.exponent: {normal: {mean: -0.897149, sd: 0.364583, truncate: [-1.626315, -0.167983]}}
particles:
  host: {material: pmma, radius: 100 um}
  guest: {material: alumina, radius: 100 nm}
  magnet: {material: magnet, radius: 1.18 mm}
nodes:
  # The sticking criterion for the real guest on the real host: Thornton & Ning's critical
  # sticking velocity, calibrated by the MD size ladder, with its band as v_crit rows.
  sticking:
    plugin: impact.sticking_law   # Thornton & Ning 1998, calibrated by the MD size ladder (docs/sticking.md)
    # The calibration's uncertainty is sampled by the design (sticking.prefactor, .exponent):
    # the node's own spread of v_crit is switched off so that it is not counted twice.
    params: {prefactor_ln_error: 0, exponent_error: 0}

  # The device: magnets (2.36 mm, 4.7 g/cm^3, 0.26 emu) and PMMA hosts (200 um, 1.19 g/cm^3) in
  # an infinite-solenoid field of 28000 A-turns/m at 60 Hz (as workflows/dem_mixture.yaml, whose
  # comments give the sources and the choices the thesis leaves open), here in a box of half
  # the thesis's lengths (a quarter of its floor) with 16 magnets and 400 hosts.
  device:
    plugin: dem.device
    params:
      box: {x: 1.25 cm, y: 1.25 cm, z: 3 cm}
      species:
        - {name: magnet, count: 16, dipole_moment: 0.26 emu,
           restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}
        - {name: host, count: 400,
           restitution: 0.8, friction: 0.5, stiffness: 100 N/m}
      contact_model: walton_braun
      wall_stiffness: 100 N/m
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      current: 5 A
      frequency: 60 Hz
      insert_height: 1 cm
      settle: 50 ms
      duration: 50 ms
      time_step: 0.5 us     # host-host t_c = 15.7 us: t_c/31 (as workflows/dem_mixture.yaml)
      stats_window: 50 ms

  # A 100 nm-radius alumina guest on each host-host collision of the device.
  # The guests between two colliding hosts share its force. With the coverage node's defaults
  # (loose_in_gap 1, a monolayer dose) the gap always holds a monolayer's guests: one level.
  adhesion:
    plugin: impact.guest_host
    params: {coverage: [1.0]}
    inputs: {collisions: device.collisions}

  # The headline: the coverage theta(t) of the hosts by bonded guests (coating.coverage): the
  # guests between two colliding hosts share the force (adhesion's loaded disc), each pressed
  # guest bonds by the contact the materials allow (auto: Maugis-Dugdale, or Maugis-Pollock where
  # the host yields) and sticks unless faster than the sticking law's v_crit; the surface
  # saturates by random sequential adsorption (0.547). A monolayer dose (Hersey) of guests. The
  # model's defaults, nothing fitted: against the experiment (docs/validation.md) it is within
  # 5 points at 1 and 3 min and 14-25 points low from 5 min on; the overlap form with a fitted
  # loose_in_gap meets all five points, but that fit fails on guest sizes it was not fitted to.
  coverage:
    plugin: coating.coverage
    inputs:
      collisions: device.collisions
      bonds: adhesion.bonds
      critical_velocity: sticking.critical_velocity

  # The analysis: the headline's time to 50 % coverage, one row per design point.
  t_stats:
    plugin: uq.statistics
    params: {output: t, where: {quantity: 50 % coverage}, bootstrap: 1000}
    inputs: {table: coverage.headline}
  t_sobol:
    plugin: uq.sobol
    params:
      output: t
      where: {quantity: 50 % coverage}
      bootstrap: 500
      inputs: [materials.pmma.yield_stress, materials.pmma.surface_energy_dispersive,
               materials.alumina.surface_energy_dispersive, materials.alumina.hamaker,
               device.species.host.restitution, device.species.host.friction, device.seed,
               coverage.dose, sticking.prefactor, sticking.exponent]
    inputs: {table: coverage.headline}
  theta_band:
    plugin: uq.statistics
    params: {output: theta, group_by: t, bootstrap: 200}
    inputs: {table: coverage.coverage}
