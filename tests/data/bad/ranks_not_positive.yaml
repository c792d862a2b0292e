# expect: :6:12: error: 'ranks' must be a whole number of MPI ranks in [1, 1048576], got 0
maic: 1
nodes:
  src:
    plugin: testkit.source
    ranks: 0
    params: {rows: 3}
