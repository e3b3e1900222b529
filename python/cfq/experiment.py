"""cfq's experiments, flows and optima from Python, as numpy arrays and dicts."""

import os

from . import _cfq
from .env import load_scenario, overrides_list


def run(path, runs=None, episodes=None, threads=None, overrides=None, out=None, resume=False, force=False,
        agent=None, variants=None):
    """Runs the experiment of scenario file `path` as `cfq run` does (with `out`, the same files in `out`) and
    returns {"curves": {variant: {"block_end_episode", "steps", "time_s", "return", "collisions"}},
    "summary": {variant: final means and standard errors, optimum}, "warnings", "threads", "wall_seconds",
    "out"}; a curve array is runs x blocks. An `out` that already holds results is refused (ValueError) unless
    resume=True (continue them) or force=True (replace them), as cfq run does.

    `agent`: a class following cfq.Agent (or a dict variant name -> class) for the variants whose
    learning.algorithm is python; each run makes one instance, cfq's runner runs it on cfq's worlds with the
    run's seeds, beside cfq's own learners.

    `variants`: a list of variant names to run (as `cfq run --variant NAME`); all when None."""
    if isinstance(variants, str):
        variants = [variants]
    return _cfq.run(str(path), runs, episodes, threads, overrides_list(overrides),
                    None if out is None else os.fspath(out), bool(resume), bool(force), agent,
                    [] if variants is None else [str(v) for v in variants])


def exact_flow(scenario):
    """N_TF of the scenario's lattice as an |S| x |A| float array, and R_TF as an |S| bool mask (Section 3;
    exact on the grid model, docs/algorithms.md reading F2). `scenario`: a path or a loaded scenario."""
    return _cfq.exact_flow(_scenario(scenario))


def optimum(scenario):
    """Value iteration on the grid model: {"steps": per cell, "policy": per cell, "mean_from_starts",
    "sweeps"}."""
    return _cfq.optimum(_scenario(scenario))


def _scenario(scenario):
    return load_scenario(scenario) if isinstance(scenario, (str, os.PathLike)) else scenario


def tables(out, variant):
    """The tables of `variant`'s first run in output directory `out` (written by cfq run or cfq.run with
    out=): {"on": "S" or "M", "q": the Q table, "n_tf": N_TF for CFQ}, numpy arrays over the loaded tables'
    own memory (no copy)."""
    return _cfq.tables(os.fspath(out), variant)
