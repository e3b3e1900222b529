# The shipped default: a 10 m x 10 m one-floor house with four rooms, goal in the top-left corner (the paper's
# Figure 2 task), on the Box2D world with a 100 x 100 square8 lattice and 16 macro-states.
# Walls run along the 2.5 m lines of the 4 x 4 macro-state grid, so that no macro-state is split by a wall;
# doorways are 1 m wide for a robot 0.3 m across.
name: house
seed: 7
include: house/base.yaml
