"""cfq.run gives what cfq run writes: the same files byte for byte, and the curves and summary as arrays."""

import csv
import json
import subprocess

import numpy as np
import pytest

import cfq
from conftest import BINARY, GRID, SOURCE

SCENARIO = SOURCE / "scenarios" / "house.yaml"
SETTINGS = ["physics.backend=grid", "experiment.block=20", "experiment.final_window=20",
            "experiment.reference.optimal=true"]


def untimed(path):
    summary = json.loads(path.read_text())
    summary.pop("timing", None)
    for v in summary["variants"]:
        v.pop("timing", None)
    return summary


def test_run_writes_what_the_cli_writes(tmp_path):
    result = cfq.run(SCENARIO, runs=2, episodes=60, threads=2, overrides=SETTINGS + ["output.plots=false"],
                     out=tmp_path / "python")
    command = [str(BINARY / "cfq"), "run", str(SCENARIO), "--runs", "2", "--episodes", "60", "--threads", "1",
               "--no-plots", "--quiet", "--out", str(tmp_path / "cli")]
    for s in SETTINGS:
        command += ["--set", s]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    for name in ("curves.csv", "config.yaml"):
        assert (tmp_path / "python" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    assert untimed(tmp_path / "python" / "summary.json") == untimed(tmp_path / "cli" / "summary.json")

    # The arrays hold the file's numbers.
    rows = list(csv.DictReader((tmp_path / "cli" / "curves.csv").open()))
    assert set(result["curves"]) == {r["variant"] for r in rows}
    for row in rows:
        curve = result["curves"][row["variant"]]
        block = list(curve["block_end_episode"]).index(int(row["block_end_episode"]))
        assert curve["steps"][int(row["run"]), block] == float(row["mean_steps"])
        assert curve["collisions"][int(row["run"]), block] == float(row["collisions"])
    summary = result["summary"]["cfq-16"]
    assert summary["runs"] == 2 and summary["optimal_steps"] > 0
    assert summary["steps"] == np.mean(result["curves"]["cfq-16"]["steps"][:, -1])  # final window = last block


def test_run_without_out_keeps_nothing_and_resumes_nothing():
    first = cfq.run(SCENARIO, runs=1, episodes=40, overrides=SETTINGS)
    second = cfq.run(SCENARIO, runs=1, episodes=40, overrides=SETTINGS)
    assert first["out"] is None
    for variant, curve in first["curves"].items():
        assert np.array_equal(curve["steps"], second["curves"][variant]["steps"])


def test_exact_flow_and_optimum():
    scenario = cfq.load_scenario(SOURCE / "scenarios" / "house" / "base.yaml", overrides={"physics.backend": "grid"})
    n_tf, r_tf = cfq.exact_flow(scenario)
    assert n_tf.shape == (10000, 8) and r_tf.shape == (10000,) and r_tf.dtype == bool
    # Definition 1: R_TF is where the mean of N_TF is at most n_min (17 by default); near walls, not everywhere.
    assert np.array_equal(r_tf, n_tf.mean(axis=1) <= 17.0)
    assert 0.05 < r_tf.mean() < 0.6
    optimum = cfq.optimum(scenario)
    assert optimum["steps"].shape == (10000,) and optimum["mean_from_starts"] > 10


def test_tables_of_a_run_as_arrays(tmp_path):
    cfq.run(SCENARIO, runs=1, episodes=30, overrides=SETTINGS + ["output.plots=false"], out=tmp_path)
    cfq16 = cfq.tables(tmp_path, "cfq-16")
    assert cfq16["on"] == "M" and cfq16["q"].shape == (16, 8) and cfq16["n_tf"].shape == (10000, 8)
    assert cfq16["q"].flags["OWNDATA"] is False  # a view over the loaded table, not a copy
    assert np.any(cfq16["q"] != 0.0)  # it learnt something
    q = cfq.tables(tmp_path, "q-100x100")
    assert q["on"] == "S" and q["q"].shape == (10000, 8) and "n_tf" not in q
    # The file's numbers, read back exactly.
    lines = (tmp_path / "tables" / "cfq-16" / "q.txt").read_text().split("\n")
    assert [float(v) for v in lines[1].split()] == list(cfq16["q"][0])


def test_run_chooses_variants_by_name():
    house = SOURCE / "scenarios" / "house.yaml"
    result = cfq.run(house, runs=1, episodes=3, overrides=GRID, variants=["cfq-16", "q-100x100"])
    assert sorted(result["summary"]) == ["cfq-16", "q-100x100"]
    with pytest.raises(ValueError, match=r"no variant 'nope' \(there are: q-100x100, coarse-q-16, cfq-16"):
        cfq.run(house, runs=1, episodes=3, overrides=GRID, variants="nope")


def test_run_summary_holds_the_greedy_evaluation_of_summary_json(tmp_path):
    result = cfq.run(SCENARIO, runs=2, episodes=40, threads=1, out=tmp_path, variants="cfq-16",
                     overrides=["physics.backend=grid", "experiment.evaluation=5", "output.plots=false"])
    written = {v["name"]: v for v in json.loads((tmp_path / "summary.json").read_text())["variants"]}
    ours, theirs = result["summary"]["cfq-16"]["evaluation"], written["cfq-16"]["evaluation"]
    assert ours["episodes"] == theirs["episodes"] == 5
    assert ours["steps"] == pytest.approx(theirs["mean_steps"]) and 0 < ours["steps"] < 20000
    assert ours["reached_goal"] == pytest.approx(theirs["reached_goal"])
    assert "evaluation" not in cfq.run(SCENARIO, runs=1, episodes=2, variants="cfq-16",
                                       overrides=["physics.backend=grid"])["summary"]["cfq-16"]
