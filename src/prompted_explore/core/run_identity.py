"""What a run *is*, so that the analysis can trust its labels.

Three checks, each made before any work is done:

* the config hash (``tags.config_hash``): the resolved config without paths, logging and resume
  flags. ``make reproduce-table`` launches only the hashes the store lacks, and a Table I cell
  averages runs of one method at one budget;
* the method: derived from what the run composes (guidance window, proposer kind, shaping, gate;
  ``method: ${composed_method:}`` in conf/train.yaml), so ``experiment=llm_sac_shaping proposer=heuristic``
  is tagged ``heuristic_sac_shaping`` and never averaged with the LLM runs; a ``method=`` typed on the
  command line that contradicts the composition fails at start;
* resume: ``resume=true`` continues a checkpoint only under the config that wrote it. The identity
  written at the run's start (``identity.json`` beside the checkpoint) is compared key by key, and a
  changed budget, window or coefficient is refused with the keys named. ``resume=auto`` (what
  ``make reproduce-table`` passes) continues a checkpoint whose identity matches and otherwise starts
  afresh, setting a stale checkpoint aside, so an interrupted reproduction loses at most the steps
  since each run's last checkpoint.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from prompted_explore.core.run_files import CHECKPOINT, CHECKPOINT_OLD, IDENTITY

VOLATILE = ("paths", "logger", "resume", "hydra", "run_name")
IDENTITY_FILE = IDENTITY
PROPOSER_PREFIX = {"llm": "llm_", "heuristic": "heuristic_", "random": "random_", "mixture": "mixture_"}
# An LLM given a prompt without ready answers (the geometry prompt: no candidate grasp or push, no rule; issue 25.3's
# attribution arm) is another method than the LLM handed the heuristic's candidates: its runs never average into
# the llm_ rows.
PROMPT_PREFIX = {"geometry_v1": "geometry_"}
# The embedded model's thread count is no part of a run's identity: one thread and two give bit-equal logits
# (tests/test_lookup_decoding.py::test_the_thread_count_changes_no_logits), so a sweep job (1 of 2 cores) and a
# lone run (2, or every core with n_threads: auto) are the same run. Every run before 2026-12-17 hashed with
# n_threads: 2, so the identity writes that value whatever the setting, and their hashes stand.
THREADS_IN_IDENTITY = 2
# Environment settings that were the env dataclasses' own defaults, not in cfg.env, until 2026-12-17, when every
# value moved into conf/env/push_grasp.yaml (core/env_settings). A run that keeps one of them at this value hashes
# as it did then, so every stored run keeps its config hash; a run that changes one hashes with it. Frozen: a later
# change of a default in the YAML is a new value, and hashes with it.
IMPLICIT_ENV_UNTIL_2026_12_17 = {
    "sim": {"gravity": -9.81, "gui": False, "table_x": [0.2, 0.95], "table_y": [-0.45, 0.45]},
    "robot": {"finger_open": 0.24, "finger_closed": 0.0, "finger_force": 8.0, "tip_force": 4.0, "arm_force": 300.0,
              "position_gain": 0.25, "max_joint_velocity": 2.0, "tool_above_tips": 0.015, "waypoint_spacing": 0.015},
    "sampler": {"target_size": [0.045, 0.055], "target_x": [0.625, 0.675], "target_y": [-0.08, 0.08],
                "neighbour_gap": [0.004, 0.015], "neighbour_thickness": [0.03, 0.045],
                "neighbour_overhang": [0.008, 0.018], "block_height": [0.04, 0.06],
                "neighbour_extra_height": [0.006, 0.015], "distractors": [1, 3]},
    "occlusion": {"jaw_open_gap": 0.09, "finger_thickness": 0.02},
    "motion": {"descend_speed": 0.5, "lift_speed": 0.8, "push_speed": 0.35, "approach_clearance": 0.008,
               "push_height": 0.025, "lift_height": 0.1, "close_steps": 24, "release_steps": 12, "settle_speed": 0.02},
    "render_width": 320,
    "render_height": 240,
}


def is_guided(guidance) -> bool:
    """The one rule for "is this run guided?": a guidance other than ``off`` with a window of more than
    zero env steps (identity, the method name and the mixer's builder all ask this)."""
    return str(guidance.get("name")) != "off" and int(guidance.get("t_guide") or 0) > 0


# guidance keys that only one epsilon schedule reads (guidance/schedule.py; YAML keys since 2026-12-17)
SCHEDULE_SHAPE_KEYS = {"decay_to": "exponential", "steps": "step"}


def identity(cfg: DictConfig) -> dict:
    """The resolved config without the volatile keys (paths, logging, resume, Hydra, run name) and
    without what the run never uses: the proposer of an unguided run, the gate's terms of a run
    without the gate, a schedule's shape key under another schedule — and without the default evaluation
    set (``eval_set=tuned``) and the default chat endpoint. Each of these rules keeps the hashes of the runs from before the key existed."""
    # drop the volatile keys before resolving: the same identity comes out inside a Hydra run and from a
    # plain compose (reproduce-table), where ${hydra:...} paths do not resolve
    kept = OmegaConf.create({k: cfg[k] for k in cfg if k not in VOLATILE})
    kept = OmegaConf.merge(kept, {})  # a detached copy: interpolations resolve within it
    data = OmegaConf.to_container(kept, resolve=True)
    guidance = data.get("guidance") or {}
    if not is_guided(guidance):
        data.pop("proposer", None)  # never called: a proposer setting does not make another unguided run
    if (data.get("proposer") or {}).get("endpoint") == "chat":
        data["proposer"].pop("endpoint")  # the endpoint of every LLM run before it was a YAML key (2026-12-17)
    embedded = (data.get("proposer") or {}).get("embedded")
    if isinstance(embedded, dict) and "n_threads" in embedded:
        embedded["n_threads"] = THREADS_IN_IDENTITY  # the thread count changes no answer: not part of what a run is
    if isinstance(data.get("env"), dict):
        data["env"] = without_implicit_env(data["env"])
    if (data.get("eval_set") or {}).get("name") == "tuned":
        data.pop("eval_set")  # the set every run before conf/eval_set/ used: their hashes stay as they were
    for key, schedule in SCHEDULE_SHAPE_KEYS.items():
        if guidance.get("schedule") != schedule:
            guidance.pop(key, None)  # never read: a linear window is the same run whatever decay_to says
    gate = data.get("gate") or {}
    if gate.get("enabled") is False:  # never used: a gate term does not make another run without the gate
        data["gate"] = {"name": gate.get("name"), "enabled": False}
    return data


def without_implicit_env(env: dict) -> dict:
    """``env`` less the settings at their pre-2026-12-17 implicit values (IMPLICIT_ENV_UNTIL_2026_12_17); a group
    left empty goes, as it was absent then."""
    out = dict(env)
    for key, implicit in IMPLICIT_ENV_UNTIL_2026_12_17.items():
        if key not in out:
            continue
        if not isinstance(implicit, dict):
            if out[key] == implicit:
                del out[key]
            continue
        if not isinstance(out[key], dict):
            continue
        group = {k: v for k, v in out[key].items() if not (k in implicit and _same(v, implicit[k]))}
        if group:
            out[key] = group
        else:
            del out[key]
    return out


def _same(value, implicit) -> bool:
    if isinstance(value, (list, tuple)) and isinstance(implicit, list):
        return list(value) == implicit
    return type(value) is type(implicit) and value == implicit


def hash_identity(data: dict) -> str:
    return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[:16]


def config_hash(cfg: DictConfig) -> str:
    """Identity of a run: the resolved config without paths, logging and resume flags."""
    return hash_identity(identity(cfg))


def composed_method(cfg: DictConfig) -> str:
    """The method name that the composed groups spell: [llm_|geometry_|heuristic_|random_]sac_(shaping|sparse|ppo_gate).

    Guided means a window of more than zero steps; the gate names the method whatever the shaping of
    its SAC phase; push_first and push_first_v0 are both Eq. (1), i.e. ``shaping``; push_goal (the
    goal-conditioned extension) is ``goal_shaping``, so it never mixes into Table I's Eq. (1) rows."""
    guided = is_guided(cfg.guidance)
    prefix = PROPOSER_PREFIX.get(str(cfg.proposer.get("kind")), "llm_") if guided else ""
    if prefix == "llm_":
        prefix = PROMPT_PREFIX.get(str(cfg.proposer.get("prompt")), prefix)
    if cfg.gate.enabled:
        mode = "ppo_gate"
    else:
        mode = {"none": "sparse", "push_goal": "goal_shaping"}.get(str(cfg.shaping.name), "shaping")
    return f"{prefix}sac_{mode}"


def register_method_resolver() -> None:
    """``method: ${composed_method:}`` (conf/train.yaml): the default label is what the run composes."""
    if not OmegaConf.has_resolver("composed_method"):
        OmegaConf.register_new_resolver("composed_method", lambda *, _root_: composed_method(_root_))


def check_method(cfg: DictConfig) -> None:
    """Fail when ``method`` contradicts the composition, naming the groups that decide it."""
    want = composed_method(cfg)
    if cfg.method == want:
        return
    parts = (f"guidance={cfg.guidance.name} (t_guide={cfg.guidance.t_guide}), proposer kind={cfg.proposer.get('kind')}, "
             f"shaping={cfg.shaping.name}, gate={cfg.gate.name}")
    raise ValueError(f"method={cfg.method} contradicts what this run composes ({parts}), which is {want}: "
                     f"use experiment={want} or method={want}, or change the override that made the difference")


def _flat(d, prefix: str = "") -> dict:
    if not isinstance(d, dict):
        return {prefix: d}
    out: dict = {}
    for k, v in d.items():
        out.update(_flat(v, f"{prefix}.{k}" if prefix else str(k)))
    return out


def identity_diff(old: dict, new: dict) -> list[str]:
    """Dotted keys whose values differ (added and removed keys too), sorted."""
    a, b = _flat(old), _flat(new)
    return sorted(k for k in set(a) | set(b) if a.get(k, "<absent>") != b.get(k, "<absent>"))


def write_identity(out: Path, cfg: DictConfig) -> None:
    """Record the identity of a run at its start, beside its checkpoint (atomically: a kill mid-write
    leaves the previous file or none, never half of one)."""
    data = identity(cfg)
    path = Path(out) / IDENTITY_FILE
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps({"config_hash": hash_identity(data), "identity": data}, sort_keys=True, default=str,
                              indent=1))
    os.replace(tmp, path)


def read_identity(path: Path) -> dict:
    """The recorded identity; ValueError naming the file if it is not one."""
    try:
        recorded = json.loads(Path(path).read_text())
        if not isinstance(recorded, dict) or not {"config_hash", "identity"} <= recorded.keys():
            raise ValueError("missing config_hash / identity")
    except ValueError as err:
        raise ValueError(f"{path} is not a run identity ({err}): the checkpoint beside it cannot be checked; "
                         "start the run afresh (resume=false or resume=auto, which sets it aside)") from err
    return recorded


def check_resume(out: Path, cfg: DictConfig) -> None:
    """Refuse to continue a checkpoint under a config other than the one that wrote it."""
    path = Path(out) / IDENTITY_FILE
    if not path.exists():
        raise FileNotFoundError(f"resume=true: {path} is missing, so the checkpoint's config cannot be checked "
                                "(a run started before identities were recorded); start it afresh")
    recorded = read_identity(path)
    # a JSON round trip so that tuples, numbers and strings compare as the file holds them
    now = json.loads(json.dumps(identity(cfg), sort_keys=True, default=str))
    if hash_identity(now) == recorded["config_hash"]:
        return
    keys = identity_diff(recorded["identity"], now)
    shown = ", ".join(f"{k}: {_flat(recorded['identity']).get(k, '<absent>')!r} -> {_flat(now).get(k, '<absent>')!r}"
                      for k in keys[:12])
    more = f" and {len(keys) - 12} more" if len(keys) > 12 else ""
    raise ValueError(f"resume=true refused: the checkpoint in {out} was written under another config "
                     f"(hash {recorded['config_hash']}, now {hash_identity(now)}); changed keys: {shown}{more}. "
                     "Resume with the original overrides, or start a new run (another run_name or resume=false)")


def resume_wanted(cfg: DictConfig, out: Path, has_checkpoint: bool) -> bool:
    """``resume``: false | true | auto. auto resumes when a checkpoint of this identity is on disk; one
    of another identity is moved to ``stale-<its hash>/`` (kept, never continued) and the run starts afresh."""
    mode = str(cfg.resume).lower()
    if mode not in ("true", "false", "auto"):
        raise ValueError(f"resume={cfg.resume!r}: use true, false or auto")
    if mode != "auto":
        return mode == "true"
    path = Path(out) / IDENTITY_FILE
    if not has_checkpoint:
        return False
    try:
        recorded = read_identity(path)["config_hash"] if path.exists() else "unknown"
    except ValueError:
        recorded = "unreadable"  # e.g. written by hand: never continued, set aside
    if recorded == config_hash(cfg):
        return True
    stale = Path(out) / f"stale-{recorded}"
    stale.mkdir(exist_ok=True)
    for name in (CHECKPOINT, CHECKPOINT_OLD, IDENTITY_FILE):
        if (Path(out) / name).exists():
            shutil.move(str(Path(out) / name), str(stale / name))
    print(f"resume=auto: the checkpoint in {out} belongs to another config ({recorded}); set aside in {stale}, "
          "starting afresh", flush=True)
    return False
