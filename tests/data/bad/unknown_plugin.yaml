# expect: :5:13: error: unknown plugin 'testkit.sorce' (did you mean 'testkit.source' or 'testkit.scale'?); searched: 
maic: 1
nodes:
  src:
    plugin: testkit.sorce
