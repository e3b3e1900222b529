# The maps study on the hall (docs/maps.md): ./build/cfq run scenarios/maps/study/hall.yaml
include: [../hall.yaml, base.yaml]
output: {dir: results/maps/hall}
