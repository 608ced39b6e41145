"""Run identity: the method is what the run composes, and resume refuses a changed config."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from prompted_explore.core.run_identity import (
    IDENTITY_FILE,
    check_method,
    check_resume,
    composed_method,
    config_hash,
    identity,
    identity_diff,
    resume_wanted,
    write_identity,
)
from test_train import _compose

CONF = Path(__file__).resolve().parents[1] / "conf"


@pytest.mark.parametrize("experiment", sorted(p.stem for p in (CONF / "experiment").glob("*.yaml")))
def test_every_experiment_is_named_by_what_it_composes(experiment):
    cfg = _compose([f"experiment={experiment}"])
    assert composed_method(cfg) == cfg.method == experiment
    check_method(cfg)


@pytest.mark.parametrize("variant", sorted(p.stem for p in (CONF / "calib").glob("*.yaml")))
def test_every_calibration_variant_passes_the_method_check(variant):
    check_method(_compose([f"calib={variant}", "budget=calib"]))


@pytest.mark.parametrize("overrides, method", [
    (["experiment=llm_sac_shaping", "proposer=heuristic"], "heuristic_sac_shaping"),
    (["experiment=llm_sac_shaping", "proposer=embedded_geometry"], "geometry_sac_shaping"),  # no ready answers
    (["experiment=llm_sac_ppo_gate", "proposer=embedded_geometry"], "geometry_sac_ppo_gate"),
    (["experiment=llm_sac_shaping", "guidance.t_guide=0"], "sac_shaping"),
    (["experiment=llm_sac_shaping", "shaping=none"], "llm_sac_sparse"),
    (["experiment=llm_sac_ppo_gate", "proposer=heuristic"], "heuristic_sac_ppo_gate"),
    (["experiment=sac_shaping", "guidance=window"], "llm_sac_shaping"),
])
def test_an_override_that_changes_the_method_changes_its_label(overrides, method):
    """Not averaged with the experiment's own runs: the tag (and run name) follow the composition."""
    cfg = _compose(overrides)
    assert cfg.method == method and cfg.run_name.startswith(method + "__")


def test_an_explicit_method_that_contradicts_the_composition_fails_naming_the_groups():
    with pytest.raises(ValueError, match=r"method=llm_sac_shaping contradicts .*proposer kind=heuristic.*heuristic_sac_shaping"):
        check_method(_compose(["experiment=llm_sac_shaping", "proposer=heuristic", "method=llm_sac_shaping"]))
    with pytest.raises(ValueError, match="shaping=none"):
        check_method(_compose(["experiment=sac_shaping", "shaping=none", "method=sac_shaping"]))


def test_the_label_is_not_part_of_a_changed_hash():
    """Deriving the label keeps the hashes of the standard runs (make reproduce-table finds them)."""
    assert config_hash(_compose(["experiment=sac_shaping"])) == config_hash(
        _compose(["experiment=sac_shaping", "method=sac_shaping"]))


def test_resume_refuses_a_changed_config_and_names_the_keys(tmp_path):
    cfg = _compose(["experiment=sac_shaping", "budget=paper"])
    write_identity(tmp_path, cfg)
    check_resume(tmp_path, _compose(["experiment=sac_shaping", "budget=paper", "resume=true",
                                     "logger.tracking_uri=sqlite:////elsewhere.db"]))  # volatile keys may change
    changed = _compose(["experiment=sac_shaping", "budget=paper", "budget.total_steps=40000", "shaping.lambda_0=0.05"])
    with pytest.raises(ValueError, match=r"changed keys: budget\.total_steps: 30000 -> 40000, shaping\.lambda_0: 0\.02 -> 0\.05"):
        check_resume(tmp_path, changed)
    with pytest.raises(ValueError, match=r"guidance\.t_guide"):
        check_resume(tmp_path, _compose(["experiment=llm_sac_shaping", "budget=paper"]))
    (tmp_path / IDENTITY_FILE).unlink()
    with pytest.raises(FileNotFoundError, match="cannot be checked"):
        check_resume(tmp_path, cfg)


def test_identity_diff_lists_added_removed_and_changed_keys():
    assert identity_diff({"a": {"b": 1, "c": 2}, "d": 1}, {"a": {"b": 1, "c": 3}, "e": 1}) == ["a.c", "d", "e"]


def test_a_real_resume_under_a_changed_budget_fails_before_training(tmp_path):
    """The whole command: a short run, then resume=true with another T_guide, refused with the key named."""
    run_dir, uri = tmp_path / "run", f"sqlite:///{tmp_path}/mlflow.db"
    args = [sys.executable, "-m", "prompted_explore.train", "experiment=heuristic_sac_shaping", "budget=quick",
            "budget.total_steps=120", "budget.eval_every=60", "budget.eval_episodes=1", "budget.final_eval_episodes=1",
            "budget.checkpoint_every=60", "guidance.t_guide=60", "algo.learning_starts=30", "algo.batch_size=16",
            "logger.progress_bar=false", "logger.gif=false", f"logger.tracking_uri={uri}", f"hydra.run.dir={run_dir}"]
    first = subprocess.run(args, cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0, first.stderr[-2000:]
    assert json.loads((run_dir / IDENTITY_FILE).read_text())["identity"]["guidance"]["t_guide"] == 60
    again = subprocess.run([*args, "guidance.t_guide=90", "resume=true"], cwd=tmp_path, capture_output=True, text=True,
                           timeout=600)
    assert again.returncode != 0
    assert "resume=true refused" in again.stderr and "guidance.t_guide: 60 -> 90" in again.stderr


def test_resume_auto_continues_only_its_own_checkpoint(tmp_path):
    cfg = _compose(["experiment=sac_shaping", "budget=paper", "resume=auto"])
    assert resume_wanted(cfg, tmp_path, has_checkpoint=False) is False  # nothing there: start
    write_identity(tmp_path, cfg)
    (tmp_path / "checkpoint").mkdir()
    assert resume_wanted(cfg, tmp_path, has_checkpoint=True) is True
    other = _compose(["experiment=sac_shaping", "budget=paper", "resume=auto", "seed=1"])
    assert resume_wanted(other, tmp_path, has_checkpoint=True) is False  # another run's checkpoint: set aside
    stale = tmp_path / f"stale-{config_hash(cfg)}"
    assert (stale / "checkpoint").is_dir() and (stale / IDENTITY_FILE).exists()
    assert not (tmp_path / "checkpoint").exists()
    assert resume_wanted(_compose(["resume=true"]), tmp_path, has_checkpoint=True) is True
    assert resume_wanted(_compose(["resume=false"]), tmp_path, has_checkpoint=True) is False
    with pytest.raises(ValueError, match="true, false or auto"):
        resume_wanted(_compose(["resume=sometimes"]), tmp_path, has_checkpoint=True)


def test_an_unguided_run_is_not_identified_by_the_proposer_it_never_calls():
    base = config_hash(_compose(["experiment=sac_shaping"]))
    assert config_hash(_compose(["experiment=sac_shaping", "proposer=heuristic"])) == base
    assert config_hash(_compose(["experiment=sac_shaping", "proposer.max_tokens=32"])) == base
    guided = config_hash(_compose(["experiment=llm_sac_shaping"]))
    assert config_hash(_compose(["experiment=llm_sac_shaping", "proposer.max_tokens=32"])) != guided


def test_a_run_without_the_gate_is_not_identified_by_the_gate_terms_it_never_uses():
    base = config_hash(_compose(["experiment=sac_shaping"]))
    assert config_hash(_compose(["experiment=sac_shaping", "gate.target_grasp_rate=0.3"])) == base
    assert config_hash(_compose(["experiment=sac_shaping", "gate.mode_prior=null"])) == base
    gated = config_hash(_compose(["experiment=llm_sac_ppo_gate"]))
    assert config_hash(_compose(["experiment=llm_sac_ppo_gate", "gate.target_grasp_rate=0.3"])) != gated
    assert config_hash(_compose(["experiment=llm_sac_ppo_gate", "gate=ppo_uniform"])) != gated


def test_a_schedules_shape_key_identifies_only_the_runs_of_that_schedule():
    """decay_to (exponential) and steps (step) are YAML keys since 2026-12-17: a linear window is the run it was
    before them whatever they say; under their own schedule they name another run."""
    base = config_hash(_compose(["experiment=llm_sac_shaping"]))
    assert config_hash(_compose(["experiment=llm_sac_shaping", "guidance.decay_to=0.2", "guidance.steps=2"])) == base
    exp = _compose(["experiment=llm_sac_shaping", "guidance.schedule=exponential"])
    assert "decay_to" in identity(exp)["guidance"] and "steps" not in identity(exp)["guidance"]
    assert config_hash(_compose(["experiment=llm_sac_shaping", "guidance.schedule=exponential", "guidance.decay_to=0.2"])) \
        != config_hash(exp) != base
    step = _compose(["experiment=llm_sac_shaping", "guidance.schedule=step"])
    assert config_hash(_compose(["experiment=llm_sac_shaping", "guidance.schedule=step", "guidance.steps=2"])) != config_hash(step)


def test_the_chat_endpoint_as_a_yaml_key_keeps_every_llm_runs_hash():
    """proposer.endpoint is a YAML key since 2026-12-17 (it was a code default, chat): chat is the run it was
    before; the text endpoint is another run."""
    base = _compose(["experiment=llm_sac_shaping"])
    assert base.proposer.endpoint == "chat" and "endpoint" not in identity(base)["proposer"]
    assert config_hash(_compose(["experiment=llm_sac_shaping", "proposer.endpoint=text"])) != config_hash(base)


def test_a_broken_identity_file_gives_a_clear_error_and_auto_sets_it_aside(tmp_path):
    """A half-written or hand-edited identity.json: resume=true refuses it naming the file; resume=auto
    never continues its checkpoint but keeps it aside."""
    cfg = _compose(["experiment=sac_shaping", "budget=paper", "resume=auto"])
    write_identity(tmp_path, cfg)
    assert not list(tmp_path.glob("*.tmp"))  # written through a temporary file, then renamed
    for text in ('{"config_hash": "ab', "[]", '{"identity": {}}'):
        (tmp_path / IDENTITY_FILE).write_text(text)
        with pytest.raises(ValueError, match="identity.json is not a run identity"):
            check_resume(tmp_path, cfg)
    (tmp_path / "checkpoint").mkdir()
    assert resume_wanted(cfg, tmp_path, has_checkpoint=True) is False
    assert (tmp_path / "stale-unreadable" / "checkpoint").is_dir() and not (tmp_path / "checkpoint").exists()


def test_the_embedded_models_thread_count_is_no_part_of_a_runs_identity():
    """One thread and two give bit-equal logits (test_lookup_decoding), so the thread setting names no other run;
    the identity writes 2, the value every run before n_threads: auto hashed with."""
    base = _compose(["experiment=llm_sac_shaping"])
    assert base.proposer.embedded.n_threads == "auto"
    assert identity(base)["proposer"]["embedded"]["n_threads"] == 2
    for n in (1, 2, 16):
        assert config_hash(_compose(["experiment=llm_sac_shaping", f"proposer.embedded.n_threads={n}"])) == config_hash(base)
    assert config_hash(_compose(["experiment=llm_sac_shaping", "proposer.embedded.n_ctx=4096"])) != config_hash(base)


def test_committed_runs_keep_their_config_hash():
    """Every run in the committed Table I stores is found again by the config that made it (so a config change
    that moves a hash makes make reproduce-table rerun everything: it must come with a migration)."""
    import pandas as pd

    results = Path(__file__).resolve().parents[1] / "experiments" / "results"
    runs = pd.concat([pd.read_csv(results / d / "runs.csv") for d in ("archive/paper", "table1")])
    runs = runs[runs["params.guidance.t_guide"].isin([0, 5000])]
    assert len(runs) >= 15
    for _, r in runs.iterrows():
        cfg = _compose([f"experiment={r['tags.method']}", f"seed={int(r['tags.seed'])}", "budget=paper"])
        assert config_hash(cfg) == r["tags.config_hash"], (r["run_id"], cfg.method)


def test_the_held_out_evaluation_set_is_its_own_run_and_shares_no_scene_with_the_tuned_set():
    tuned, held = _compose(["experiment=sac_shaping"]), _compose(["experiment=sac_shaping", "eval_set=heldout"])
    assert config_hash(held) != config_hash(tuned)
    assert "eval_set" not in identity(tuned) and identity(held)["eval_set"]["name"] == "heldout"
    # seeded episodes: seed_offset + 10,000 x seed + i for seeds 0-9 and 200 episodes, plus one per scene file
    def seeds(s):
        return {s.seed_offset + 10_000 * seed + i for seed in range(10) for i in range(200)} | {
            s.seed_offset + j for j in range(36)}
    assert not seeds(tuned.eval_set) & seeds(held.eval_set)
    root = Path(__file__).resolve().parents[1]
    tuned_files = {p.read_text().split("\n", 2)[2] for p in (root / tuned.eval_set.scenes).rglob("*.yaml")}
    held_files = {p.read_text().split("\n", 2)[2] for p in (root / held.eval_set.scenes).rglob("*.yaml")}
    assert len(tuned_files) == len(held_files) == 36 and not tuned_files & held_files


def test_one_rule_decides_whether_a_run_is_guided(tmp_path):
    from prompted_explore.core.run_identity import is_guided
    from prompted_explore.run.builders import build_mixer

    off_with_window = _compose(["experiment=sac_shaping", "guidance.t_guide=5000"], tmp_path)
    assert not is_guided(off_with_window.guidance) and off_with_window.method == "sac_shaping"
    assert build_mixer(off_with_window, tmp_path) == (None, None)  # named unguided, and built unguided
    guided = _compose(["experiment=heuristic_sac_shaping"], tmp_path)
    assert is_guided(guided.guidance) and build_mixer(guided, tmp_path)[0] is not None
    assert not is_guided(_compose(["experiment=heuristic_sac_shaping", "guidance.t_guide=0"]).guidance)
