# Base of base_child.yaml, with a value of the wrong type.
body:
  spacing: thin
