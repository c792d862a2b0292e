maic: 1
name: dem-placed
doc: >
  Explicit placement from a CSV (particles_file, as a restart from another code would give it)
  and per-pair contact values (pairs). Two magnets placed head-to-tail 6 mm apart attract with
  F = 6 mu0 m^2 / (4 pi r^4) (no field, no gravity), meet and rebound with the magnet-magnet
  restitution set under `pairs`; the hosts at rest stay put. The collisions table's metadata
  lists the values every pair used (contact_<pair>).
  Run: maic run workflows/dem_placed.yaml -o out-placed
seed: 1
nodes:
  device:
    plugin: dem.device
    params:
      box: {x: 1 cm, y: 1 cm, z: 1 cm}
      species:
        - {name: magnet, count: 0, radius: 1.18 mm, density: 4.7 g/cm^3, dipole_moment: 0.26 emu,
           restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}
        - {name: host, count: 0, radius: 100 um, density: 1.19 g/cm^3, stiffness: 100 N/m}
      particles_file: data/two_magnets_head_to_tail.csv
      pairs:
        magnet-magnet: {restitution: 0.5, friction: 0.2}
      gravity: 0
      settle: 0 s
      duration: 100 ms
      time_step: 0.5 us
