maic: 1
name: dem-magnets
doc: >
  The magnets-only studies of thesis sec. 4.3.1, 4.3.3 and 4.3.4: magnets of 2.36 mm (4.7 g/cm^3,
  0.26 emu; 50 of them weigh 1.6 g) in the 2.5 x 2.5 x 6 cm box, spun by the infinite-solenoid
  field B = mu0 N I0 sin(2 pi f t) z (thesis eq 4.17). One node per figure, each a sweep:
  count      20, 100, 200 magnets at 28000 A-turns/m (Fig. 4.2);
  flux       5600, 28000, 56000 A-turns/m at I0 = 5 A, by the turns per metre (Fig. 4.3);
  current    1, 5, 10 A at 5600 turns/m (Fig. 4.4);
  size       25, 50, 100 magnets of 1.6 g in all (radii 1.487, 1.18, 0.937 mm; the moment
             scales with the volume: 0.52, 0.26, 0.13 emu) (Fig. 4.5);
  frequency  15, 30, 60, 120 Hz (Figs 4.14-4.16);
  scale      the box x1.5, x2, x4, at constant magnets per volume (all lengths: 169, 400, 3200
             magnets) and at constant height (x and y only: 113, 200, 800) (Figs 4.9-4.13).
  Each run inserts the magnets at random in the bottom 1 cm, lets them settle with the field off,
  then switches it on; times count from the switch-on. Outputs: number_density (5 horizontal
  cells) and mean_speeds every 10 ms, speed_distributions at the end, collision counts.
  DEFAULT DURATIONS ARE SHORT (50 ms settling + 100 ms, the scale node 30 ms + 20 ms; a few
  minutes on 2 cores). The thesis's figures average 1 to 5 s after the start (Figs 4.4, 4.5) or
  show t = 0.3 to 1.8 s: set duration: 2 s (and settle: 0.2 s) for them. The thesis gives neither
  the frequency of these runs (60 Hz here, the C-coil's line frequency), the turns per metre of
  the current study, the three magnet sizes, the frequencies of the sweep, the spring constants,
  nor the time step: those are choices (docs/reproduction.md).
  Run: maic run workflows/dem_magnets.yaml -o out
seed: 1
nodes:
  count:
    doc: Fig. 4.2, number of magnets (28000 A-turns/m)
    plugin: dem.device
    params:
      # magnet-magnet t_c = 0.42 ms (K1 = 1000 N/m, e = 0.8): the step is t_c / 80
      box: {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      current: 5 A
      frequency: 60 Hz
      insert_height: 1 cm
      settle: 50 ms
      duration: 100 ms
      time_step: 5 us
      sample_every: 10 ms
      density_cells: 5
    sweep:
      species:
        - [{name: magnet, count: 20, radius: 1.18 mm, density: 4.7 g/cm^3, dipole_moment: 0.26 emu,
            restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}]
        - [{name: magnet, count: 100, radius: 1.18 mm, density: 4.7 g/cm^3, dipole_moment: 0.26 emu,
            restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}]
        - [{name: magnet, count: 200, radius: 1.18 mm, density: 4.7 g/cm^3, dipole_moment: 0.26 emu,
            restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}]
  flux:
    doc: Fig. 4.3, 5600, 28000, 56000 A-turns/m at 5 A by the turns per metre (50 magnets)
    plugin: dem.device
    params:
      species: &magnets50
        - {name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3, dipole_moment: 0.26 emu,
            restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}
      box: {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: solenoid
      current: 5 A
      frequency: 60 Hz
      insert_height: 1 cm
      settle: 50 ms
      duration: 100 ms
      time_step: 5 us
      sample_every: 10 ms
      density_cells: 5
    sweep:
      turns_per_metre: [1120 1/m, 5600 1/m, 11200 1/m]
  current:
    doc: Fig. 4.4, 1, 5, 10 A at 5600 turns/m (50 magnets)
    plugin: dem.device
    params:
      species: *magnets50
      box: {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      frequency: 60 Hz
      insert_height: 1 cm
      settle: 50 ms
      duration: 100 ms
      time_step: 5 us
      sample_every: 10 ms
      density_cells: 5
    sweep:
      current: [1 A, 5 A, 10 A]
  size:
    doc: Fig. 4.5, three magnet sizes at 1.6 g in all, moment proportional to the volume
    plugin: dem.device
    params:
      box: {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      current: 5 A
      frequency: 60 Hz
      insert_height: 1 cm
      settle: 50 ms
      duration: 100 ms
      time_step: 5 us
      sample_every: 10 ms
      density_cells: 5
    sweep:
      species:
        - [{name: magnet, count: 25, radius: 1.487 mm, density: 4.7 g/cm^3, dipole_moment: 0.52 emu,
            restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}]
        - [{name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3, dipole_moment: 0.26 emu,
            restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}]
        - [{name: magnet, count: 100, radius: 0.9366 mm, density: 4.7 g/cm^3, dipole_moment: 0.13 emu,
            restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}]
  frequency:
    doc: Figs 4.14-4.16, frequency of the current (50 magnets, 5 A, 37.5 ml)
    plugin: dem.device
    params:
      species: *magnets50
      box: {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      current: 5 A
      insert_height: 1 cm
      settle: 50 ms
      duration: 100 ms
      time_step: 5 us
      sample_every: 10 ms
      density_cells: 5
    sweep:
      frequency: [15 Hz, 30 Hz, 60 Hz, 120 Hz]
  scale:
    doc: >
      Figs 4.9-4.13, the box scaled x1.5, x2, x4 at constant magnets per volume (all lengths)
      and at constant height; dipole forces cut at 1 cm (8.5 diameters: 0.02 % of the contact
      force) so that 3200 magnets stay affordable
    plugin: dem.device
    params:
      species: *magnets50
      box: {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      current: 5 A
      frequency: 60 Hz
      insert_height: 1 cm
      sample_every: 10 ms
      density_cells: 5
      # 3200 magnets at x4: with the 1 cm cutoff the dipole pairs come from a cell list (8,700
      # pairs a step instead of 5.1 M; 0.42 ms a step instead of 270 ms, bench/dem/
      # dem_dipole_bench.cpp), so the thesis's settle: 0.2 s, duration: 1.8 s cost about a minute
      # for the x4 box; the defaults here are a smoke run
      settle: 30 ms
      duration: 20 ms
      time_step: 15 us      # t_c / 27
      dipole_cutoff: 1 cm
    sweep:
      scale_mode: [all, horizontal]
      box_scale: [1.5, 2, 4]
