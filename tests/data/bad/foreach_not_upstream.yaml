# expect: :12:14: error: foreach node 'src2' is not upstream of 'total' (did you mean 'src'?): none of its inputs come from it, directly or through other nodes; upstream of 'total': src
maic: 1
nodes:
  src:
    plugin: testkit.source
    sweep: {rows: [1, 2]}
  src2:
    plugin: testkit.source
    sweep: {rows: [3, 4]}
  total:
    plugin: testkit.sum
    foreach: src2
    inputs: {samples: src.samples}
