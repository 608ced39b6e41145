"""Numeric settings outside their domain fail before any work, naming the key (config_domains)."""

from pathlib import Path

import pytest

from prompted_explore.core.config_domains import DOMAINS, check_domains
from prompted_explore.train import train
from test_train import _compose

CONF = Path(__file__).resolve().parents[1] / "conf"


@pytest.mark.parametrize("experiment", sorted(p.stem for p in (CONF / "experiment").glob("*.yaml")))
@pytest.mark.parametrize("budget", ["quick", "paper"])
def test_every_shipped_experiment_lies_in_the_domains(experiment, budget):
    check_domains(_compose([f"experiment={experiment}", f"budget={budget}"]))


@pytest.mark.parametrize("variant", sorted(p.stem for p in (CONF / "calib").glob("*.yaml")))
def test_every_calibration_variant_lies_in_the_domains(variant):
    check_domains(_compose([f"calib={variant}", "budget=calib"]))


def test_every_domain_key_exists_in_some_composition():
    cfgs = [_compose(["experiment=llm_sac_ppo_gate"]), _compose(["experiment=llm_sac_shaping"])]
    from omegaconf import OmegaConf

    missing = [k for k in DOMAINS if all(OmegaConf.select(c, k, default="<absent>") == "<absent>" for c in cfgs)]
    assert missing == []  # a misspelt rule would silently check nothing


@pytest.mark.parametrize("override, named", [
    ("guidance.t_guide=-5", "guidance.t_guide=-5 (must be >= 0"),
    ("algo.gamma=1.5", "algo.gamma=1.5 (must be in [0, 1])"),
    ("algo.tau=0", "algo.tau=0.0 (must be in (0, 1])"),
    ("budget.final_eval_episodes=0", "budget.final_eval_episodes=0"),
    ("guidance.eps0=nan", "guidance.eps0=nan"),
    ("guidance.decay_to=1.0", "guidance.decay_to=1.0 (must be in (0, 1))"),
    ("guidance.steps=0", "guidance.steps=0 (must be >= 1"),
    ("budget.thresholds=[0.7,1.5]", "budget.thresholds contains 1.5"),
    ("env.task.max_primitives=0", "env.task.max_primitives=0 (must be >= 1"),
])
def test_a_value_outside_its_domain_is_refused_with_its_key(override, named):
    with pytest.raises(ValueError, match="outside their domain") as e:
        check_domains(_compose(["experiment=llm_sac_shaping", override]))
    assert named in str(e.value)


def test_the_gate_fraction_and_every_bad_key_are_named_at_once():
    with pytest.raises(ValueError) as e:
        check_domains(_compose(["experiment=llm_sac_ppo_gate", "gate.low_level_fraction=1.0", "gate.mode_prior=2",
                                "algo.ppo.n_epochs=0"]))
    msg = str(e.value)
    assert "gate.low_level_fraction=1.0" in msg and "gate.mode_prior=2" in msg and "algo.ppo.n_epochs=0" in msg
    with pytest.raises(ValueError, match=r"gate\.mode_prior=0\.2 \(must be in \[0\.5, 1\)"):
        check_domains(_compose(["experiment=llm_sac_ppo_gate", "gate.mode_prior=0.2"]))  # the gate's own rule


def test_train_refuses_before_it_opens_a_run(tmp_path):
    db = tmp_path / "mlflow.db"
    cfg = _compose(["experiment=llm_sac_shaping", "guidance.t_guide=-5", f"logger.tracking_uri=sqlite:///{db}"],
                   tmp_path)
    with pytest.raises(ValueError, match=r"guidance\.t_guide=-5"):
        train(cfg)
    assert not db.exists() and not (tmp_path / "run").exists()  # nothing was started, nothing to clean up
