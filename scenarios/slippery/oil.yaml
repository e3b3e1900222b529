# The slippery-ground study (docs/slippery.md), oily ground: the same house, learners and planner as normal.yaml,
# with an oil patch (mu 0.05: 0.49 m/s^2 of grip) across the lower living room, where the shortest way from the
# bedroom's doorway turns towards the goal, around the sofa.
name: oil
include: normal.yaml
world:
  ground:
    patches:
      - {name: oil, rect: [0.1, 5.1, 4.9, 7.4], friction: 0.05}
output: {dir: results/slippery/oil}
