# A real floor (the rotated lab) cut into uniform blocks: C1 fails, and cfq check says what to use instead.
name: uniform
include: ../../../scenarios/floors/rotated-lab.yaml
macro_states: {auto: null, uniform: [4, 4]}
