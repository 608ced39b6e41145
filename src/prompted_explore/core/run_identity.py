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
PROPOSER_PREFIX = {"llm": "llm_", "heuristic": "heuristic_", "random": "random_"}


def is_guided(guidance) -> bool:
    """The one rule for "is this run guided?": a guidance other than ``off`` with a window of more than
    zero env steps (identity, the method name and the mixer's builder all ask this)."""
    return str(guidance.get("name")) != "off" and int(guidance.get("t_guide") or 0) > 0


def identity(cfg: DictConfig) -> dict:
    """The resolved config without the volatile keys (paths, logging, resume, Hydra, run name) and
    without what the run never uses: the proposer of an unguided run, the gate's terms of a run
    without the gate — and without the default evaluation set (``eval_set=tuned``)."""
    # drop the volatile keys before resolving: the same identity comes out inside a Hydra run and from a
    # plain compose (reproduce-table), where ${hydra:...} paths do not resolve
    kept = OmegaConf.create({k: cfg[k] for k in cfg if k not in VOLATILE})
    kept = OmegaConf.merge(kept, {})  # a detached copy: interpolations resolve within it
    data = OmegaConf.to_container(kept, resolve=True)
    guidance = data.get("guidance") or {}
    if not is_guided(guidance):
        data.pop("proposer", None)  # never called: a proposer setting does not make another unguided run
    if (data.get("eval_set") or {}).get("name") == "tuned":
        data.pop("eval_set")  # the set every run before conf/eval_set/ used: their hashes stay as they were
    gate = data.get("gate") or {}
    if gate.get("enabled") is False:  # never used: a gate term does not make another run without the gate
        data["gate"] = {"name": gate.get("name"), "enabled": False}
    return data


def hash_identity(data: dict) -> str:
    return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[:16]


def config_hash(cfg: DictConfig) -> str:
    """Identity of a run: the resolved config without paths, logging and resume flags."""
    return hash_identity(identity(cfg))


def composed_method(cfg: DictConfig) -> str:
    """The method name that the composed groups spell: [llm_|heuristic_|random_]sac_(shaping|sparse|ppo_gate).

    Guided means a window of more than zero steps; the gate names the method whatever the shaping of
    its SAC phase; push_first and push_first_v0 are both Eq. (1), i.e. ``shaping``; push_goal (the
    goal-conditioned extension) is ``goal_shaping``, so it never mixes into Table I's Eq. (1) rows."""
    guided = is_guided(cfg.guidance)
    prefix = PROPOSER_PREFIX.get(str(cfg.proposer.get("kind")), "llm_") if guided else ""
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
