# A later task of a transfer sequence whose flow no earlier task writes (tests/CMakeLists.txt: transfer.*).
name: orphan
include: ../../../scenarios/transfer/task-1.yaml
output: {dir: results/transfer/orphan}
variants:
  - name: cfq-online-16-transfer
    learning:
      algorithm: cfq-online
      flow: {source: file, file: ../../../results/transfer/no-such-task/tables/cfq-online-16/flow.txt}
