# The maps study on the office (docs/maps.md): ./build/cfq run scenarios/maps/study/office.yaml
include: [../office.yaml, base.yaml]
output: {dir: results/maps/office}
