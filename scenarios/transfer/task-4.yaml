# Task 4 of the transfer sequence (task-1.yaml, docs/transfer.md): the same house, the goal in the bottom-left room.
# On-line CFQ from scratch against on-line CFQ starting from task 1's learnt flow; CFQ with the exact flow for
# reference. Needs task 1's output: run the sequence with  tools/transfer.py
name: transfer-task-4
include: task-1.yaml
goal: {rect: [0.1, 0.1, 1.0, 0.9]}
output: {dir: results/transfer/task-4, cache: ""}
variants:
  - {name: cfq-online-16, learning: {algorithm: cfq-online}}
  - name: cfq-online-16-transfer
    learning:
      algorithm: cfq-online
      flow: {source: file, file: ../../results/transfer/task-1/tables/cfq-online-16/flow.txt}
  - {name: cfq-exact-16, learning: {algorithm: cfq}}
