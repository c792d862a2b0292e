# expect: :9:14: error: foreach refers to missing node 'scr' (did you mean 'src'?)
maic: 1
nodes:
  src:
    plugin: testkit.source
    sweep: {rows: [1, 2]}
  total:
    plugin: testkit.sum
    foreach: scr
    inputs: {samples: src.samples}
