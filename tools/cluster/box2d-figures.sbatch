#!/bin/bash
# The paper's Figures 9-11 on the Box2D world at full size (200 runs x 10,000 episodes each), over MPI ranks
# with SLURM (docs/cluster.md). Submit from the repository's top folder after the README's set-up:
#   sbatch tools/cluster/box2d-figures.sbatch
# Every (variant, run) is a job of its own; the outputs are the same bytes whatever the number of ranks, and an
# interrupted job continues with the same script (--resume keeps every completed run).
#SBATCH --job-name=cfq-box2d-figures
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=16
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=cfq-box2d-figures-%j.log
set -euo pipefail
# One experiment for the three figures (scenarios/paper/box2d/fig9-11.yaml), so that Q-learning on S, most of
# the cost, runs once: about 21 core-hours measured (docs/reproduction.md), 2,600 jobs.
srun ./build/cfq run scenarios/paper/box2d/fig9-11.yaml --runs 200 --episodes 10000 --threads 1 --resume \
     --no-plots --out results/paper/box2d-full
# The figures, once, on the login node or here:
#   /usr/bin/python3 tools/cfq/plot.py --curves results/paper/box2d-full 'fig9=^(q-100x100|coarse-q-)' \
#       'fig10=^(q-100x100|cfq-[0-9])' 'fig11=^(q-100x100|cfq-online-)'

