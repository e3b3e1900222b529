# The maps study on the depot (docs/maps.md): ./build/cfq run scenarios/maps/study/depot.yaml
include: [../depot.yaml, base.yaml]
output: {dir: results/maps/depot}
