# expect: :9:14: error: 'foreach' must name an upstream node, got ["src", "other"]
maic: 1
nodes:
  src:
    plugin: testkit.source
    sweep: {rows: [1, 2]}
  total:
    plugin: testkit.sum
    foreach: [src, other]
    inputs: {samples: src.samples}
