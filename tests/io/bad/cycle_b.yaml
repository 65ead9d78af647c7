# Base of cycle_a.yaml, which closes the cycle.
base: cycle_a.yaml
