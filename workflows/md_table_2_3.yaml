maic: 1
name: md-table-2-3
doc: >
  Thesis chapter 2 with md.collision: Table 2.3's binding energies (epsilon, epsilon/5,
  epsilon/10, epsilon/100) swept at the base velocity, and the qualitative findings of sec. 2.1.2
  (head-on sticks at the base velocity; offset 0.75 D separates at 10x; offset 1.2 D passes at
  10x). Base velocity: the thesis's 1.816e11 read as sigma/s = 62.5 m/s (docs/errata.md 5, I6). The
  default size is 152 molecules per particle to keep the run affordable (minutes on 2 cores);
  the thesis's size is `molecules: 336` (the alternative in each node's comment).
  Run: maic run workflows/md_table_2_3.yaml -o out
seed: 1
nodes:
  # Table 2.3: epsilon swept at the base velocity, head-on. Every input of a run is reduced (KE in
  # epsilon, dt in tau), so the SI velocity of a given reduced run scales as sqrt(epsilon/m): at a
  # fixed SI velocity, epsilon/100 is a 10x faster reduced impact.
  table_2_3:
    plugin: md.collision
    params:
      molecules: 152          # thesis: 336
      velocity: 62.5 m/s
      steps: 20000
    sweep:
      epsilon: [1.725e-21 J, 3.45e-22 J, 1.725e-22 J, 1.725e-23 J]
  # Sec. 2.1.1: head-on at the base velocity sticks.
  head_on:
    plugin: md.collision
    params:
      molecules: 152          # thesis: 336
      velocity: 62.5 m/s
  # Sec. 2.1.2.2: offset 0.75 D at 10x the base velocity separates.
  offset_075_fast:
    plugin: md.collision
    params:
      molecules: 152          # thesis: 336
      offset: 0.75
      velocity: 625 m/s
  # Sec. 2.1.2.6: offset 1.2 D at 10x passes (with a 2.5 sigma cutoff, 1.2 D is at the edge of
  # the interaction range: docs/modelling-notes.md "MD").
  offset_12_fast:
    plugin: md.collision
    params:
      molecules: 152          # thesis: 336
      offset: 1.2
      velocity: 625 m/s
