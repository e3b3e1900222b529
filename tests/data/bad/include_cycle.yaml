include: support/cycle_b.yaml
name: bad
