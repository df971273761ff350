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

from dataclasses import dataclass, field
from typing import Any, Optional

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING, DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from coactive_torch.errors import DataError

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
    scope_features: bool = MISSING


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
class PersonaSchema:
    """The simulated user's hidden path weights θ* (feature name → weight)."""

    _target_: str = MISSING
    name: str = MISSING
    theta: dict[str, float] = MISSING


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


@dataclass
class EvalConfig:
    """``python -m coactive_torch.eval`` (``conf/eval.yaml``)."""

    checkpoint: str = MISSING
    split: str = MISSING
    limit: Optional[int] = MISSING


SCHEMAS: dict[tuple[str | None, str], type] = {
    (None, "train_schema"): TrainConfig,
    (None, "eval_schema"): EvalConfig,
    ("learning", "learning_schema"): LearningSchema,
    ("planner", "planner_schema"): PlannerSchema,
    ("attribution", "attribution_schema"): AttributionSchema,
    ("feedback", "feedback_schema"): FeedbackSchema,
    ("persona", "persona_schema"): PersonaSchema,
}
"""(group, name) → dataclass, as the YAML files' defaults lists name them."""


def check_config(cfg: DictConfig, schema: type, *, source: str) -> None:
    """Refuse keys a ``+key=value`` override added that ``schema`` does not know.

    Hydra's ``+`` adds keys even under a structured config (that is what ``+`` means), so a
    typo such as ``+train.pasess=2`` would be silently ignored; merging into the schema
    rejects it.

    Raises:
        DataError: naming ``source`` and Hydra's message (the key and where it sits).
    """
    # As plain data: merging the composed (already typed, opened) config would keep the key.
    plain = OmegaConf.create(OmegaConf.to_container(cfg, resolve=False))
    try:
        OmegaConf.merge(OmegaConf.structured(schema), plain)
    except OmegaConfBaseException as exc:
        raise DataError(
            source, str(getattr(exc, "full_key", "") or "<config>"), str(exc).splitlines()[0]
        ) from None


def register_schemas() -> None:
    """Store every schema in Hydra's ConfigStore (idempotent)."""
    cs = ConfigStore.instance()
    for (group, name), node in SCHEMAS.items():
        cs.store(group=group, name=name, node=node)


register_schemas()
