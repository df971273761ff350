"""Structured configs: the types and keys of the train and eval apps' configs.

Registered in Hydra's ConfigStore and named first in each YAML file's defaults list (the
documented "schema" pattern), so a value of the wrong type (``seed=abc``) or a key that does
not exist (``+train.pasess=2``) fails at compose time with Hydra's own message, naming the
key. The values and their explanations live in the YAML files (``coactive_torch/conf/``);
the dataclasses hold only types (``MISSING`` where the YAML gives the value).

Groups whose files name different classes (``grounding``, ``planner``, ``feedback``,
``attribution``, ``persona``, ``logger``) are typed by their own schema where the keys are
fixed, and are otherwise open mappings whose ``_target_`` builds the part
(``learning.factory.build``).
"""

from __future__ import annotations

import math
import re
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Optional

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING, DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from coactive_torch.errors import CheckpointError, DataError
from coactive_torch.learning.run_identity import config_digest
from coactive_torch.learning.targets import allowed_targets, check_targets

# Hydra reads these annotations at runtime: Optional/List spellings, not PEP 604 unions.
# ruff: noqa: UP045


@dataclass
class DataSection:
    """Where scenes and instructions come from (``None``: the shipped ones)."""

    scenes_dir: Optional[str] = MISSING
    instruction_files: Optional[list[str]] = MISSING


@dataclass
class LoopSection:
    """The training loop's schedule (see ``learning.loop.LoopConfig``)."""

    passes: int = MISSING
    eval_every: int = MISSING
    checkpoint_every: int = MISSING
    image_every: int = MISSING
    train_limit: Optional[int] = MISSING
    test_limit: Optional[int] = MISSING
    progress: bool = MISSING
    stop_after: Optional[int] = MISSING


@dataclass
class LearningSchema:
    """The learner and its update rule (``learning.learner.CoactiveLearner``)."""

    _target_: str = MISSING
    mode: str = MISSING
    batch_size: int = MISSING
    lr_lang: float = MISSING
    lr_plan: float = MISSING
    update_lang: bool = MISSING
    update_plan: bool = MISSING
    boolean_weight: float = MISSING
    average: bool = MISSING
    k: int = MISSING
    lang_target: str = MISSING


@dataclass
class PlannerSchema:
    """The trajectory planner (``learning.factory.make_planner``)."""

    _target_: str = MISSING
    k: int = MISSING
    candidates: int = MISSING
    arm_candidates: int = MISSING
    base_planners: list[str] = MISSING
    arm_planners: list[str] = MISSING
    seed: int = MISSING
    initial_weights: Optional[dict[str, float]] = MISSING
    pool_store: Optional[str] = MISSING


@dataclass
class AttributionSchema:
    """Credit assignment (``attribution.attributor.Attributor``)."""

    _target_: str = MISSING
    mode: str = MISSING
    hidden: int = MISSING
    lr: float = MISSING
    seed: int = MISSING
    lang_margin: float = MISSING
    check: bool = MISSING
    replan: bool = MISSING
    deform: bool = MISSING
    scope_features: bool = MISSING
    network_gate: bool = False  # absent from configs saved before the switch existed
    gate_modules: list[str] = field(default_factory=lambda: ["lang", "plan"])
    reread_rejected: bool = False  # absent from configs saved before the switch existed
    gate_lang_readings: bool = False  # absent from configs saved before the switch existed
    network_inputs: str = "deviation"  # absent from configs saved before the switch existed


@dataclass
class NoiseSchema:
    """Noisy answers mixed into a simulated user's (``feedback.noisy.NoisyUser``)."""

    fraction: float = MISSING
    adversarial: float = MISSING


@dataclass
class FeedbackSchema:
    """A simulated user (``user``: any class's keys), wrapped in noise by ``_target_``."""

    _target_: str = MISSING
    user: Any = MISSING
    noise: NoiseSchema = field(default_factory=NoiseSchema)


@dataclass
class PointingSchema:
    """A persona's pointing precision (``feedback.pointing.Pointing``)."""

    base_sigma: float = MISSING
    gripper_sigma: float = MISSING
    undershoot: list[float] = MISSING
    reclicks: int = MISSING
    second_edit: float = MISSING
    wrong_part: float = MISSING


@dataclass
class PersonaSchema:
    """A simulated person: hidden path weights θ* and pointing precision; or a panel of them.

    A persona has ``theta`` (feature name → weight) and ``pointing`` (absent: exact clicks);
    a panel has ``members`` (name → persona) instead (``feedback.persona``).
    """

    _target_: str = MISSING
    name: str = MISSING
    theta: Optional[dict[str, float]] = None
    pointing: Optional[PointingSchema] = None
    members: Optional[dict[str, Any]] = None


@dataclass
class ReplaySection:
    """``+exp=replay``: learn from a feedback store's corrections (``learning.replay_run``)."""

    store: str = MISSING
    checkpoint: Optional[str] = MISSING


@dataclass
class TrainConfig:
    """``python -m coactive_torch.train`` (``conf/config.yaml``)."""

    grounding: Any = MISSING
    planner: PlannerSchema = MISSING
    feedback: FeedbackSchema = MISSING
    persona: PersonaSchema = MISSING
    attribution: AttributionSchema = MISSING
    learning: LearningSchema = MISSING
    logger: Any = MISSING
    name: str = MISSING
    seed: int = MISSING
    data: DataSection = field(default_factory=DataSection)
    train: LoopSection = field(default_factory=LoopSection)
    resume: bool = MISSING
    checkpoint_dir: str = MISSING
    trusted_targets: list[str] = field(default_factory=list)
    replay: Optional[ReplaySection] = None


@dataclass
class EvalConfig:
    """``python -m coactive_torch.eval`` (``conf/eval.yaml``)."""

    checkpoint: str = MISSING
    split: str = MISSING
    limit: Optional[int] = MISSING
    data: DataSection = field(default_factory=DataSection)
    trusted_targets: list[str] = field(default_factory=list)


@dataclass
class ServeConfig:
    """``python -m coactive_torch.serve`` (``conf/serve.yaml``)."""

    checkpoint: Optional[str] = MISSING
    store: str = MISSING
    host: str = MISSING
    port: int = MISSING
    token: Optional[str] = MISSING
    checkpoint_dir: Optional[str] = MISSING
    checkpoint_every: int = MISSING
    reopen_hours: float = MISSING
    trusted_targets: list[str] = field(default_factory=list)


SCHEMAS: dict[tuple[str | None, str], type] = {
    (None, "train_schema"): TrainConfig,
    (None, "eval_schema"): EvalConfig,
    (None, "serve_schema"): ServeConfig,
    ("learning", "learning_schema"): LearningSchema,
    ("planner", "planner_schema"): PlannerSchema,
    ("attribution", "attribution_schema"): AttributionSchema,
    ("feedback", "feedback_schema"): FeedbackSchema,
    ("persona", "persona_schema"): PersonaSchema,
}
"""(group, name) → dataclass, as the YAML files' defaults lists name them."""


MAX_PASSES = 1000
MAX_SEED = 2**32 - 1
NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]{0,127}")
"""A run name: one path component, no separators, no leading dot (it names folders)."""


def _integer(lo: int, hi: int | None = None, *, none: bool = False) -> Callable[[Any], str]:
    def check(v: Any) -> str:
        if v is None:
            return "" if none else "must be set"
        if isinstance(v, bool) or not isinstance(v, int):
            return f"expected an integer, got {v!r}"
        if v < lo or (hi is not None and v > hi):
            return (
                f"must be in [{lo}, {hi}], got {v}"
                if hi is not None
                else f"must be ≥ {lo}, got {v}"
            )
        return ""

    return check


def _real(lo: float, hi: float | None = None, *, above: bool = False) -> Callable[[Any], str]:
    def check(v: Any) -> str:
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            return f"expected a finite number, got {v!r}"
        if (v <= lo if above else v < lo) or (hi is not None and v > hi):
            bound = f"> {lo}" if above else f"≥ {lo}"
            return f"must be {bound}" + (f" and ≤ {hi}" if hi is not None else "") + f", got {v}"
        return ""

    return check


def _one_of(*choices: str) -> Callable[[Any], str]:
    return lambda v: "" if v in choices else f"must be one of {list(choices)}, got {v!r}"


def _run_name(v: Any) -> str:
    if isinstance(v, str) and NAME.fullmatch(v):
        return ""
    return f"must be letters, digits, '_', '.', '+' or '-' (it names folders), got {v!r}"


def _weights(v: Any) -> str:
    if v is None:
        return ""
    if not isinstance(v, dict):
        return f"expected a mapping of feature name to weight, got {v!r}"
    for name, w in v.items():
        msg = _real(-math.inf)(w)
        if msg:
            return f"{name}: {msg}"
    return ""


def _persona(v: Any, path: str = "") -> str:
    """What is wrong with a persona (or a panel's members, recursively): "" if nothing."""
    at = f"{path}." if path else ""
    if not isinstance(v, dict):
        return f"{path or '<persona>'}: expected a mapping, got {v!r}"
    pointing = v.get("pointing")
    if pointing is not None:
        if not isinstance(pointing, dict):
            return f"{at}pointing: expected a mapping, got {pointing!r}"
        # Imported here: the package import (which registers these schemas) stays free of torch.
        from coactive_torch.feedback.pointing import pointing_problem

        problem = pointing_problem(pointing)
        if problem:
            return f"{at}pointing.{problem[0]}: {problem[1]}"
    members = v.get("members")
    if members is None:
        problem = _weights(v.get("theta")) if path else ""  # the top level's: persona.theta
        return f"{at}theta.{problem}" if problem else ""
    if not isinstance(members, dict) or not members:
        return f"{at}members: expected a mapping of name to persona, got {members!r}"
    if v.get("theta") is not None or pointing is not None:
        return f"{at}members: a panel has members, not a theta or pointing of its own"
    for name, member in members.items():
        problem = _persona(member, f"{at}members.{name}")
        if problem:
            return problem
    return ""


def _replay_store(v: Any) -> str:
    if v is None:  # no replay configured
        return ""
    if isinstance(v, str) and v.strip() and v != MISSING:
        return ""
    return f"must name a feedback store (a SQLite file or a SQLAlchemy URL), got {v!r}"


RANGES: dict[type, tuple[tuple[str, Callable[[Any], str]], ...]] = {}
"""Per schema: (dotted key, check) where a check returns "" or what is wrong with the value."""


def check_config(cfg: DictConfig, schema: type, *, source: str) -> None:
    """Refuse unknown keys and values out of range, before any work starts.

    Hydra's ``+`` adds keys even under a structured config (that is what ``+`` means), so a
    typo such as ``+train.pasess=2`` would be silently ignored; merging into the schema
    rejects it. Types are the schema's; ranges (``train.passes`` in [1, 1000], probabilities
    in [0, 1], finite learning rates, …) are :data:`RANGES`.

    Raises:
        DataError: naming ``source``, the key and the problem.
    """
    # As plain data: merging the composed (already typed, opened) config would keep the key.
    plain = OmegaConf.create(OmegaConf.to_container(cfg, resolve=False))
    try:
        OmegaConf.merge(OmegaConf.structured(schema), plain)
        resolved = OmegaConf.to_container(cfg, resolve=True)
    except (OmegaConfBaseException, OverflowError, ValueError, TypeError, RecursionError) as exc:
        # OmegaConf re-raises a conversion's own error (e.g. OverflowError for a 400-digit
        # float) with the key attached: every failure here is a value the config cannot hold.
        raise DataError(source, _failing_key(exc), str(exc).splitlines()[0]) from None
    for key, check in RANGES.get(schema, ()):
        value: Any = resolved
        for part in key.split("."):
            value = value.get(part) if isinstance(value, dict) else None
        problem = check(value)
        if problem:
            raise DataError(source, key, problem)


def _failing_key(exc: BaseException) -> str:
    """The dotted key an OmegaConf error is about (its attribute, or the "full_key:" line)."""
    key = getattr(exc, "full_key", "")
    if not key:
        for line in str(exc).splitlines():
            name = line.strip().removeprefix("full_key:").strip()
            if line.strip().startswith("full_key:") and name:
                key = name
                break
    return str(key or "<config>")


RANGES[TrainConfig] = (
    ("name", _run_name),
    ("seed", _integer(0, MAX_SEED)),
    ("train.passes", _integer(1, MAX_PASSES)),
    ("train.eval_every", _integer(0)),
    ("train.checkpoint_every", _integer(0)),
    ("train.image_every", _integer(0)),
    ("train.train_limit", _integer(1, none=True)),
    ("train.test_limit", _integer(1, none=True)),
    ("train.stop_after", _integer(1, none=True)),
    ("learning.mode", _one_of("online", "batch")),
    ("learning.lang_target", _one_of("literal", "completion")),
    ("learning.batch_size", _integer(1)),
    ("learning.lr_lang", _real(0.0)),
    ("learning.lr_plan", _real(0.0)),
    ("learning.boolean_weight", _real(0.0)),
    ("learning.k", _integer(1)),
    ("planner.k", _integer(1)),
    ("planner.candidates", _integer(1)),
    ("planner.arm_candidates", _integer(1)),
    ("planner.seed", _integer(0, MAX_SEED)),
    ("planner.initial_weights", _weights),
    ("attribution.mode", _one_of("heuristic", "learned", "combined")),
    ("attribution.network_inputs", _one_of("deviation", "geometry")),
    ("attribution.hidden", _integer(1)),
    ("attribution.lr", _real(0.0, above=True)),
    ("attribution.lang_margin", _real(0.0)),
    ("feedback.noise.fraction", _real(0.0, 1.0)),
    ("feedback.noise.adversarial", _real(0.0, 1.0)),
    ("persona.theta", _weights),
    ("persona", _persona),
    ("replay.store", _replay_store),
)
RANGES[ServeConfig] = (
    ("store", lambda v: "" if isinstance(v, str) and v.strip() else f"must be set, got {v!r}"),
    ("host", lambda v: "" if isinstance(v, str) and v.strip() else f"must be set, got {v!r}"),
    ("port", _integer(0, 65535)),
    ("checkpoint_every", _integer(0)),
    ("reopen_hours", _real(0.0)),
)
RANGES[EvalConfig] = (
    ("split", _one_of("train", "test")),
    ("limit", _integer(1, none=True)),
)


def checkpoint_config(
    meta: dict, *, source: str, trusted_targets: Sequence[str] = ()
) -> dict[str, Any]:
    """A checkpoint's saved config, verified as data before anything is built from it.

    Raises:
        CheckpointError: the metadata holds no config.
        DataError: a ``_target_`` outside the allow-list (checked first: nothing the file
            names is imported before), or a config the training schema refuses.
    """
    cfg = meta.get("config")
    if not isinstance(cfg, dict):
        raise CheckpointError(f"{source}: metadata has no config (cannot rebuild the modules)")
    check_targets(cfg, allowed=allowed_targets(trusted_targets), source=f"{source}: config")
    # A saved config is resolved already: an interpolation in it could only be an edit.
    where = _first_interpolation(cfg)
    if where is not None:
        raise DataError(f"{source}: config", where, "interpolations are not allowed here")
    try:
        node = OmegaConf.create(cfg)
    except (OmegaConfBaseException, OverflowError, ValueError, TypeError, RecursionError) as exc:
        raise DataError(f"{source}: config", "<config>", str(exc).splitlines()[0]) from None
    check_config(node, TrainConfig, source=f"{source}: config")
    return cfg


def _first_interpolation(node: Any, path: str = "") -> str | None:
    if isinstance(node, str):
        return (path or "<config>") if "${" in node else None
    items = (
        node.items()
        if isinstance(node, dict)
        else enumerate(node)
        if isinstance(node, list)
        else ()
    )
    for key, value in items:
        found = _first_interpolation(value, f"{path}.{key}" if path else str(key))
        if found is not None:
            return found
    return None


def _config_digest(*, _root_: DictConfig) -> str:
    """``${config_digest:}``: the run identity's digest (``learning.run_identity``)."""
    # Without the keys that hold the digest or Hydra's own, so resolving it cannot recurse.
    tree = OmegaConf.to_container(_root_, resolve=False)
    tree.pop("checkpoint_dir", None)
    tree.pop("hydra", None)
    return config_digest(OmegaConf.to_container(OmegaConf.create(tree), resolve=True))


class HydraApp:
    """Runs a ``@hydra.main`` app so that a config Hydra refuses exits 2, like our own checks.

    Hydra reports a bad override (``seed=abc``, an unknown group option) with its own message
    and exit status 1, the status of a crash; a config error is the user's to fix, so it gets
    the project's 2 (``error: FILE: FIELD: PROBLEM`` and friends). The job marks itself
    started (:meth:`started`), so a failure inside the job keeps its own status.
    """

    def __init__(self) -> None:
        self._job_started = False

    def started(self) -> None:
        """Called first thing in the job function."""
        self._job_started = True

    def run(self, hydra_main: Callable[[], None]) -> None:
        """Call ``hydra_main()``; exit 2 if Hydra failed before the job began."""
        try:
            hydra_main()
        except SystemExit as exc:
            if exc.code == 1 and not self._job_started:
                sys.exit(2)
            raise


def register_schemas() -> None:
    """Store every schema in Hydra's ConfigStore (idempotent)."""
    cs = ConfigStore.instance()
    for (group, name), node in SCHEMAS.items():
        cs.store(group=group, name=name, node=node)
    if not OmegaConf.has_resolver("config_digest"):
        OmegaConf.register_new_resolver("config_digest", _config_digest)


register_schemas()
