# expect: :6:12: error: node 'src': 'ranks' is for MPI-parallel components, and testkit.source runs each instance on one process
maic: 1
nodes:
  src:
    plugin: testkit.source
    ranks: 2
    params: {rows: 3}
