# expect: :6:5: error: unknown node key 'param' (did you mean 'params'?); allowed: plugin, params, sweep, sample, foreach, ranks, inputs, doc
maic: 1
nodes:
  src:
    plugin: testkit.source
    param: {rows: 3}
