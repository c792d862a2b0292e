# expect: :3:1: error: unknown top-level key 'nodez' (did you mean 'nodes'?); allowed: maic, name, seed, plugin_path, particles, materials, sample, nodes, doc
maic: 1
nodez:
  src: {plugin: testkit.source}
