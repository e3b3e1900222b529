# loop-normal.yaml with ice (mu 0.02: 0.2 m/s^2 of grip, 2.5 m to stop from 1 m/s) over the short way's turn:
# the east half of the bottom corridor and the right corridor up to the goal. A robot that reaches the turn at
# full command slides on into the cliff and restarts; one that slows down in time must cross the ice slowly and
# then gather speed north on it, which takes longer than the dry detour over the top (about 19 s against 16 s,
# docs/slippery.md). Here slippery ground changes the best route.
name: loop-ice
include: loop-normal.yaml
world:
  ground:
    patches:
      - {name: cliff, rect: [9.3, 0.1, 9.9, 1.6], reset_to_start: true}
      - {name: ice, rect: [5.5, 0.1, 9.3, 1.6], friction: 0.02}
      - {name: ice-north, rect: [8.0, 1.6, 9.9, 4.6], friction: 0.02}
output: {dir: results/slippery/loop-ice}
