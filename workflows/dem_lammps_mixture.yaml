maic: 1
name: dem-lammps-mixture
doc: >
  The thesis mixture (sec. 4.3.2 / 4.4: 50 magnets of 2.36 mm, 4.7 g/cm^3, 0.26 emu, and 1000
  PMMA hosts of 200 um, 1.19 g/cm^3, in the 2.5 x 2.5 x 6 cm box, inserted in its bottom 1 cm,
  settled with the field off, then spun by the solenoid field of workflows/dem_mixture.yaml)
  with Hertz-Mindlin contacts (Young's modulus 5 MPa for every species and the walls, as
  workflows/stiffness_study.yaml), on both backends from the same placement: dem.device and
  dem_lammps.device (LAMMPS's library, docs/dem_lammps.md). The two collision logs are compared
  in distribution by scripts/dem_backends_ks.py (issue 19 part 4; numbers in
  docs/dem_lammps.md). About 20 s on 2 cores, most of it LAMMPS.
  Run: maic run workflows/dem_lammps_mixture.yaml -o out
       python3 scripts/dem_backends_ks.py out/collisions_maic.csv out/collisions_lammps.csv
seed: 1
nodes:
  maic_engine:
    plugin: dem.device
    params: &mixture  # the device, written once: the lammps node takes the same mapping
      box: {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      species:
        - {name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3, dipole_moment: 0.26 emu,
           youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.8, friction: 0.5}
        - {name: host, count: 1000, radius: 100 um, density: 1.19 g/cm^3,
           youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.8, friction: 0.5}
      contact_model: hertz_mindlin
      wall_youngs_modulus: 5 MPa
      wall_poisson_ratio: 0.3
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      current: 5 A
      frequency: 60 Hz
      gravity: 9.81 m/s^2
      insert_height: 1 cm
      settle: 0.1 s
      duration: 40 ms
      time_step: 0          # automatic: collision time / 25 of the stiffest pair at 1 m/s
      stats_window: 0 s     # the whole duration after the switch-on
      sample_every: 2 ms
  lammps:
    plugin: dem_lammps.device
    params: *mixture
  export_maic:
    plugin: io.write_csv
    params: {path: collisions_maic.csv}
    inputs: {table: maic_engine.collisions}
  export_lammps:
    plugin: io.write_csv
    params: {path: collisions_lammps.csv}
    inputs: {table: lammps.collisions}
