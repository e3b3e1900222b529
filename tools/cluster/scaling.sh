#!/usr/bin/env bash
# The scaling measurement of docs/cluster.md: the Box2D Figure 10 scenario at 4 runs x 400 episodes, one thread
# per rank, one process against mpirun -np 2, twice each; prints total wall seconds, the runner's wall and its
# plan_seconds (the serial set-up). Outputs in /tmp/scale1 and /tmp/scale2.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
C=/work/main/build/cfq; S=/work/main/scenarios/paper/box2d/fig10.yaml
A=(--runs 4 --episodes 400 --threads 1 --no-plots --quiet --force)
for rep in 1 2; do
  s=$(date +%s.%N); $C run $S "${A[@]}" --out /tmp/scale1 > /dev/null; e=$(date +%s.%N)
  echo "np1 rep$rep total $(echo "$e - $s" | bc) $(/usr/bin/python3 -c "import json;t=json.load(open('/tmp/scale1/summary.json'))['timing'];print(t['wall_seconds'],t['plan_seconds'])")"
  s=$(date +%s.%N); mpirun --oversubscribe -np 2 $C run $S "${A[@]}" --out /tmp/scale2 > /dev/null; e=$(date +%s.%N)
  echo "np2 rep$rep total $(echo "$e - $s" | bc) $(/usr/bin/python3 -c "import json;t=json.load(open('/tmp/scale2/summary.json'))['timing'];print(t['wall_seconds'],t['plan_seconds'])")"
done
cmp /tmp/scale1/curves.csv /tmp/scale2/curves.csv && echo same-curves
