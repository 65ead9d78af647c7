# Bases cycle_a -> cycle_b -> cycle_a: an error at cycle_b's base key.
base: cycle_b.yaml
