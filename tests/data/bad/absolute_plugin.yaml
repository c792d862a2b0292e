# expect: :5:15: error: plugin: '/tmp/abs.comp': the library '/tmp/abs' must be a plain name (letters, digits, '_', '-'), found on the plugin path; a path is not allowed
# issue 16 (security): an absolute plugin name loaded /tmp/abs.so during validate
maic: 1
nodes:
  a: {plugin: /tmp/abs.comp}
