maic: 1
name: dem-mixture
doc: >
  The MAIC device DEM of thesis sec. 4.3.2 / 4.4: 50 magnets (2.36 mm, 4.7 g/cm^3, 0.26 emu)
  and 1000 PMMA hosts (200 um diameter, 1.19 g/cm^3) in the 2.5 x 2.5 x 6 cm box, inserted at
  random in its bottom 1 cm and settled under gravity with the field off, then the magnets spun
  by an infinite-solenoid field B = mu0 N I0 sin(2 pi f t) z (thesis eq 4.17) with I0 = 5 A and
  N I0 = 28000 amp-turns/m (Fig. 4.3's middle case; N = 5600 turns/m). Every output time counts
  from the switch-on. The thesis does not state the spring constants, the time step, the
  frequency or how long it let the bed settle: the values below are choices (docs/reproduction.md).
  DEFAULT IS A SHORT RUN (0.1 s settling + 40 ms with the field on; a minute or two on 2 cores,
  host-host collisions included). The thesis's setting (sec. 4.4.1: 17,887 collisions in 0.1 s
  after deposition, 2,769 particle-particle, 968 host-host): settle: 0.2 s, duration: 0.1 s.
  Run: maic run workflows/dem_mixture.yaml -o out
seed: 1
nodes:
  device:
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
      # The thesis does not give f for these runs (Fig. 4.14 and 4.42 vary it; 60 Hz is the
      # line frequency of the C-coil, sec. 4.3.3): 60 Hz is a choice.
      frequency: 60 Hz
      gravity: 9.81 m/s^2
      # A 1 cm fill falls in 45 ms instead of the 110 ms from the full 6 cm; the magnets are at
      # rest and the hosts on the floor (rolling: no rolling resistance) after 0.1 s.
      insert_height: 1 cm
      settle: 0.1 s         # thesis setting: 0.2 s (docs/reproduction.md)
      duration: 40 ms       # thesis setting: 0.1 s
      # host-host t_c = 15.7 us: t_c/31 (tests/dem: e within 1 % at this step)
      time_step: 0.5 us
      stats_window: 0 s     # 0: the whole duration after the switch-on
      density_cells: 5
      sample_every: 2 ms
      speed_times: [0 s, 40 ms]
      speed_bins: 20
  export:
    plugin: io.write_csv
    params: {path: dem_collisions.csv}
    inputs: {table: device.collisions}
