# expect: :3:1: error: plugin_path: this workflow brings its own plugin folders, whose libraries run code when loaded; trust it with --allow-workflow-plugins (or MAIC_ALLOW_WORKFLOW_PLUGINS=1), or give the folder as --plugin-path
# issue 16 (security): a workflow's plugin_path ran its libraries' constructors during validate
plugin_path: [plugs]
maic: 1
nodes:
  a: {plugin: io.concat}
