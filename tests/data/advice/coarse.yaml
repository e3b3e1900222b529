# The depot with too few cells for the robot: cfq check and cfq run say so and name cells that suit it.
name: coarse
include: ../../../scenarios/maps/depot.yaml
discretisation: {cells: [60, 40]}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
