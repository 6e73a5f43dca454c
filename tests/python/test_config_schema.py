"""The config schema as Python sees it: the attributes' docs, and ``graspling config``."""

from __future__ import annotations

import json
from pathlib import Path

import graspling as g
import pytest
from graspling.cli import main

REPO = Path(__file__).parents[2]


def test_config_attributes_document_unit_range_and_meaning():
    assert (
        g.experiment.TrialConfig.timeout.__doc__
        == "(s, > 0) simulated time before the reach is given up"
    )
    assert g.touch.GraspTestConfig.grace_time.__doc__.startswith("(s, [0, 1000]) ")
    assert "(trials, touches)" in g.experiment.Stage1Config.noise_clock.__doc__
    # A schedule's unit is its section's.
    assert g.learn.AnnealingConfig.initial.__doc__.startswith("(the schedule's unit, >= 0) ")
    assert not hasattr(g.experiment.Stage1Config(), "novelty_noise")  # a removed option


def test_graspling_config_prints_checks_and_documents(tmp_path, capsys):
    assert main(["config"]) == 0
    assert json.loads(capsys.readouterr().out) == json.loads(
        g.experiment.ExperimentConfig().to_json()
    )
    f = tmp_path / "c.json"
    f.write_text('{"stage1": {"trials": 7}}')
    assert main(["config", str(f)]) == 0
    assert json.loads(capsys.readouterr().out)["stage1"]["trials"] == 7
    assert main(["config", "--reference"]) == 0
    assert capsys.readouterr().out == (REPO / "docs" / "config-reference.md").read_text()
    f.write_text('{"stage1": {"novelty_noise": 1.2}}')
    with pytest.raises(g.ConfigError, match="stage1.novelty_noise: unknown key .*removed"):
        g.experiment.ExperimentConfig.load(f)
