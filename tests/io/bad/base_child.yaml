# The child's own problem and its base's problem are both reported, each in its own file.
base: base_parent.yaml
render:
  width: 0
