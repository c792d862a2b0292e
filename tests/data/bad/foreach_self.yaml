# expect: :9:14: error: node 'total' cannot run foreach over itself: name the upstream node whose instances it follows
maic: 1
nodes:
  src:
    plugin: testkit.source
    sweep: {rows: [1, 2]}
  total:
    plugin: testkit.sum
    foreach: total
    inputs: {samples: src.samples}
