# The maps study on the house-offset (docs/maps.md): ./build/cfq run scenarios/maps/study/house-offset.yaml
include: [../house-offset.yaml, base.yaml]
output: {dir: results/maps/house-offset}
