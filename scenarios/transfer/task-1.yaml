# The flow reused across tasks (Section 3; docs/transfer.md): four tasks in one house, each with its own goal.
# Task 1 (the paper's goal, top-left) learns the compulsory flow on-line from scratch; tasks 2-4 compare on-line
# CFQ from scratch with on-line CFQ that starts from the flow task 1 learnt (learning.flow.source: file, its
# first run's tables/cfq-online-16/flow.txt). Run the sequence with:  tools/transfer.py
name: transfer-task-1
include: ../paper/base.yaml
experiment:
  runs: 20
  episodes: 4000
  reference: {optimal: true}
output: {dir: results/transfer/task-1, cache: ""}
variants:
  - {name: cfq-online-16, learning: {algorithm: cfq-online}}
