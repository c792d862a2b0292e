maic: 1
name: dem-c-coil
doc: >
  The magnets over the experiment's C-coil (thesis sec. 4.3.5, Tables 4.1-4.4; issue 14 part 3):
  1.6 g of magnets (50 x 2.36 mm, 0.26 emu) in the 2.5 x 2.5 x 6 cm bottle standing vertical,
  or lying horizontal (6 x 2.5 x 2.5 cm), over a coil at 60 Hz whose field is "approximately 35
  mT in its vicinity". Measured on video: 686 rad/s and 48 cm/s vertical, 550 rad/s and 58 cm/s
  horizontal. The thesis gives no geometry of the coil: it is modelled here as one flat coil
  (a circular loop of 2.5 cm radius, the bottle's size) 1 cm below the bottle's floor, its axis
  vertical, scaled to 35 mT at the floor's centre (field_strength): a field with the gradient a
  uniform solenoid lacks (docs/device.md). The bottle's own walls are flat (the box).
  Nodes: vertical_uniform, the thesis's infinite solenoid (the old baseline); vertical and
  horizontal over the coil with the contact values of docs/reproduction.md (e = 0.8, mu = 0.5
  everywhere); vertical_fitted, the magnets' restitution and the walls' restitution and friction
  FITTED to the vertical bottle's speeds (10 trial runs, docs/reproduction.md "Over the C-coil"),
  and horizontal_fitted, the same values on the horizontal bottle: the prediction. The *_measured
  nodes repeat vertical/horizontal and the fitted pair with the magnets' moment the thesis reports
  as measured, 0.52 emu (sec. 4.3.5; its DEM used 0.26). The nodes over the coil write 500 frames
  per second (the video's rate) for scripts/dem_video_speeds.py, which measures the speeds as the
  video did (chords over 2-4 frames, magnets at the camera's wall).
  The *_c_core nodes replace the flat coil by the two poles of a C-shaped core (an electromagnet
  whose flux leaves one pole face and returns into the other, so the field above the gap arches
  from vertical over a pole to horizontal over the gap): two loops of 1 cm radius, 3 cm apart
  along x (the horizontal bottle lies along the pole line), 0.5 cm below the floor, in opposite phase, scaled to 35 mT at
  the floor's centre; the measured moment and the fitted contacts (the geometry is our choice,
  not a fit: docs/reproduction.md "Over the C-coil").
  About 6 minutes on 2 cores. Run: maic run workflows/dem_c_coil.yaml -o out -j 2 -t 2
seed: 1
nodes:
  vertical_uniform:
    plugin: dem.device
    params:
      box: &vertical {x: 2.5 cm, y: 2.5 cm, z: 6 cm}
      species: &magnets
        - {name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3,
           dipole_moment: 0.26 emu, restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: solenoid
      turns_per_metre: 5600 1/m
      field_strength: 35 mT
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  vertical:
    plugin: dem.device
    params:
      box: *vertical
      species: *magnets
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: loops
      trajectory_every: 2 ms   # the video's 500 frames per second
      loops: &coil_vertical [{centre: [1.25 cm, 1.25 cm, -1 cm], axis: [0, 0, 1], radius: 2.5 cm}]
      field_strength: 35 mT
      field_point: &floor_vertical [1.25 cm, 1.25 cm, 0 cm]
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  horizontal:
    plugin: dem.device
    params:
      box: &horizontal {x: 6 cm, y: 2.5 cm, z: 2.5 cm}
      species: *magnets
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: loops
      trajectory_every: 2 ms   # the video's 500 frames per second
      loops: &coil_horizontal [{centre: [3 cm, 1.25 cm, -1 cm], axis: [0, 0, 1], radius: 2.5 cm}]
      field_strength: 35 mT
      field_point: &floor_horizontal [3 cm, 1.25 cm, 0 cm]
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  # FITTED on the vertical bottle: magnets e = 0.95 (mu 0.5 kept), walls e = 0.95, mu = 1.0
  vertical_fitted:
    plugin: dem.device
    params:
      box: *vertical
      species: &magnets_fitted
        - {name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3,
           dipole_moment: 0.26 emu, restitution: 0.95, friction: 0.5, stiffness: 1000 N/m}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      wall_restitution: 0.95
      wall_friction: 1.0
      field_mode: loops
      trajectory_every: 2 ms   # the video's 500 frames per second
      loops: *coil_vertical
      field_strength: 35 mT
      field_point: *floor_vertical
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  # the prediction: the fitted values on the horizontal bottle
  horizontal_fitted:
    plugin: dem.device
    params:
      box: *horizontal
      species: *magnets_fitted
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      wall_restitution: 0.95
      wall_friction: 1.0
      field_mode: loops
      trajectory_every: 2 ms   # the video's 500 frames per second
      loops: *coil_horizontal
      field_strength: 35 mT
      field_point: *floor_horizontal
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  # The measured moment (thesis sec. 4.3.5: "0.52 emu (as measured in experiments)"), a priori
  # contacts as vertical/horizontal
  vertical_measured:
    plugin: dem.device
    params:
      box: *vertical
      species: &magnets_measured
        - {name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3,
           dipole_moment: 0.52 emu, restitution: 0.8, friction: 0.5, stiffness: 1000 N/m}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: loops
      trajectory_every: 2 ms
      loops: *coil_vertical
      field_strength: 35 mT
      field_point: *floor_vertical
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  horizontal_measured:
    plugin: dem.device
    params:
      box: *horizontal
      species: *magnets_measured
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      field_mode: loops
      trajectory_every: 2 ms
      loops: *coil_horizontal
      field_strength: 35 mT
      field_point: *floor_horizontal
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  # The measured moment with the contacts FITTED above (on the vertical bottle at 0.26 emu)
  vertical_measured_fitted:
    plugin: dem.device
    params:
      box: *vertical
      species: &magnets_measured_fitted
        - {name: magnet, count: 50, radius: 1.18 mm, density: 4.7 g/cm^3,
           dipole_moment: 0.52 emu, restitution: 0.95, friction: 0.5, stiffness: 1000 N/m}
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      wall_restitution: 0.95
      wall_friction: 1.0
      field_mode: loops
      trajectory_every: 2 ms
      loops: *coil_vertical
      field_strength: 35 mT
      field_point: *floor_vertical
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  horizontal_measured_fitted:
    plugin: dem.device
    params:
      box: *horizontal
      species: *magnets_measured_fitted
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      wall_restitution: 0.95
      wall_friction: 1.0
      field_mode: loops
      trajectory_every: 2 ms
      loops: *coil_horizontal
      field_strength: 35 mT
      field_point: *floor_horizontal
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  # The C-core's two poles (opposite phase) under the bottle's floor, along its long axis
  vertical_c_core:
    plugin: dem.device
    params:
      box: *vertical
      species: *magnets_measured_fitted
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      wall_restitution: 0.95
      wall_friction: 1.0
      field_mode: loops
      trajectory_every: 2 ms
      loops: [{centre: [-0.25 cm, 1.25 cm, -0.5 cm], axis: [0, 0, 1], radius: 1 cm},
              {centre: [2.75 cm, 1.25 cm, -0.5 cm], axis: [0, 0, 1], radius: 1 cm, phase: 180 deg}]
      field_strength: 35 mT
      field_point: *floor_vertical
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
  horizontal_c_core:
    plugin: dem.device
    params:
      box: *horizontal
      species: *magnets_measured_fitted
      contact_model: walton_braun
      wall_stiffness: 1000 N/m
      wall_restitution: 0.95
      wall_friction: 1.0
      field_mode: loops
      trajectory_every: 2 ms
      loops: [{centre: [1.5 cm, 1.25 cm, -0.5 cm], axis: [0, 0, 1], radius: 1 cm},
              {centre: [4.5 cm, 1.25 cm, -0.5 cm], axis: [0, 0, 1], radius: 1 cm, phase: 180 deg}]
      field_strength: 35 mT
      field_point: *floor_horizontal
      frequency: 60 Hz
      settle: 0 s
      duration: 1 s
      time_step: 5 us
      sample_every: 10 ms
