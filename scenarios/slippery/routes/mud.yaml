# mud-normal.yaml with mud across the middle of the room (3.4 m of its 5.8), between the pillars: 3 m deep, grip mu 0.3, and
# cost_rate 3 (each second on it costs as much as three more seconds of travel: the wear and energy of
# crossing). Straight through costs about 6.4 + 3 x 3 = 15.4; round the mud, through the 0.8 m gap beside a pillar, about 7.6 of
# dry travel: here the ground changes the best route (docs/slippery.md).
name: mud
include: mud-normal.yaml
world:
  ground:
    patches:
      - {name: mud, rect: [2.5, 1.3, 5.5, 4.7], friction: 0.3, cost_rate: 3.0}
output: {dir: results/slippery/mud}
