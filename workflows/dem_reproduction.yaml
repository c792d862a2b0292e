maic: 1
name: dem-reproduction
doc: >
  The runs behind the DEM table of docs/reproduction.md (thesis sec. 4.3.5 and 4.4.1), at the
  thesis's length (several minutes on 2 cores).
  magnets   50 magnets of 2.36 mm alone in the 2.5 x 2.5 x 6 cm box at 28000 A-turns/m
            (mu0 N I0 = 35 mT, the experiment's field, thesis sec. 4.3.5) and 60 Hz, placed at
            random in the whole box and falling with the field on from t = 0 (the thesis's
            procedure of sec. 4.3), for 1 s; 0.26 emu (the thesis's runs) and 0.52 emu (the
            measured moment), the alternating solenoid field of the thesis (eq 4.17) and a field
            of the same magnitude rotating at 60 Hz (the experiments' coils, sec. 4.3).
  mixture   50 magnets + 1000 PMMA hosts (workflows/dem_mixture.yaml) settled for 0.2 s from a
            1 cm fill, then 0.1 s with the field on: the collision counts of sec. 4.4.1.
  Run: maic run workflows/dem_reproduction.yaml -o out
seed: 1
nodes:
  magnets:
    plugin: dem.device
    params:
      box: {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      turns_per_metre: 5600 1/m
      current: 5 A
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
      speed_times: [0.3 s, 0.6 s, 0.9 s]
      speed_bins: 20
    sweep:
      field_mode: [solenoid, rotating]
      species:
        - [{name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3,
            dipole_moment: 0.26 emu, restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}]
        - [{name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3,
            dipole_moment: 0.52 emu, restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}]
  mixture:
    plugin: dem.device
    params:
      box: {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      species:
        - {name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3, dipole_moment: 0.26 emu,
           restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}
        - {name: host, count: 1000, radius: 100 um, density: 1.19 g/cm^3,
           restitution: 0.8, friction: 0.5, stiffness: 100 N/m}
      contact_model: walton_braun
      wall_stiffness: 100 N/m
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      current: 5 A
      frequency: 60 Hz
      insert_height: 1 cm
      settle: 0.2 s
      duration: 0.1 s
      time_step: 0.5 us
      stats_window: 0 s
      sample_every: 5 ms
      speed_times: [0 s, 50 ms, 0.1 s]
      speed_bins: 20
