# The maps study on the shipped house (docs/maps.md): ./build/cfq run scenarios/maps/study/house.yaml
include: [../../house/base.yaml, base.yaml]
name: house
seed: 7
output: {dir: results/maps/house}
