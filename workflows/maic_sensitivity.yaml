maic: 1
name: maic-sensitivity
doc: >
  The process engineer's decision: how the coating time and the coating quality respond to the
  field strength (coil current), the field frequency and the number of magnets. The chain of
  workflows/maic_pmma_alumina.yaml (same small device: a box of half the thesis's lengths, 400
  PMMA hosts), with dem.device swept over current x frequency x magnets (3 x 3 x 3 = 27 device
  runs) and every downstream node run once per device run (`foreach`), so that each output table
  carries the device's swept columns. About a minute on 2 cores (47 s measured).
  Read the answer with: maic show out coating_time.coating_time; maic show out quality.quality -n 200
  Run: maic run workflows/maic_sensitivity.yaml -o out
seed: 1
# The particles, defined once for every node (docs/writing-workflows.md, "Particles and
# materials"): the DEM's species of the same names take their radius and density from here, the
# adhesion its guest and host, the coating models the host's material and the sizes.
particles:
  host: {material: pmma, radius: 100 um}
  guest: {material: alumina, radius: 100 nm}
  magnet: {material: magnet, radius: 1.18 mm}
nodes:
  # The sticking criterion: v_crit of two LJ (argon, thesis Table 2.1) nanoparticles, head-on
  # and at half a diameter offset. A guest impact faster than v_crit does not transfer.
  sticking:
    plugin: md.critical_velocity
    params: {molecules: 55, seeds: 1, tolerance: 0.2}
    sweep:
      offset: [0, 0.5]

  # The device of workflows/maic_pmma_alumina.yaml (its comments and workflows/dem_mixture.yaml's
  # give the sources and the choices the thesis leaves open), swept below.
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
      insert_height: 1 cm
      settle: 50 ms
      duration: 50 ms
      time_step: 0.5 us     # host-host t_c = 15.7 us: t_c/31 (as workflows/dem_mixture.yaml)
      stats_window: 50 ms
    # Coil current (B = mu0 N I0: 8.8, 17.6, 35.2 mT at 5600 turns/m), frequency, and the
    # number of magnets (a field inside the species list: `species.magnet.count`, a number
    # column in every table downstream).
    sweep:
      current: [2.5 A, 5 A, 10 A]
      frequency: [30 Hz, 60 Hz, 120 Hz]
      species.magnet.count: [8, 16, 32]

  # A 100 nm-radius alumina guest on each host-host collision of the device.
  adhesion:
    plugin: impact.guest_host
    foreach: device
    inputs: {collisions: device.collisions}

  coating_time:
    plugin: coating.contact_area_time
    foreach: device
    inputs: {collisions: device.collisions}

  # Q(t) with P_t from the bonds: a guest bonds when its van der Waals attraction exceeds the
  # separation force, and transfers unless its impact is faster than v_crit. `md`
  # (Maugis-Dugdale) is the adhesion theory valid across the whole Tabor range; quality_rogers
  # decides the bond with the Rogers-Reed plastic radius, as the thesis does (its "15 %").
  quality:
    plugin: coating.alonso_quality
    foreach: adhesion
    params:
      theory: md
      times: [1 min, 10 min, 30 min, 1 h, 10 h]
    inputs:
      collisions: device.collisions
      bonds: adhesion.bonds
      critical_velocity: sticking.critical_velocity
  quality_rogers:
    plugin: coating.alonso_quality
    foreach: adhesion
    params:
      theory: rp
      times: [1 min, 10 min, 30 min, 1 h, 10 h]
    inputs:
      collisions: device.collisions
      bonds: adhesion.bonds
      critical_velocity: sticking.critical_velocity

  # A second coating time from the kinetic theory of granular gases at the granular temperature
  # and solid fraction the DEM measured, with real-PMMA Hertz patches; its terms table also
  # compares the DEM's host-host count with the kinetic prediction.
  kinetic:
    plugin: coating.kinetic_time
    foreach: device
    inputs: {collisions: device.collisions, granular_state: device.granular_state}
