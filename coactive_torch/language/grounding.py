"""Grounding noun phrases to scene objects: a log-linear model over references.

For a noun-phrase meaning :class:`~coactive_torch.language.semantics.Ref` and a scene
with ``N`` objects, :func:`ref_scores` gives ``s: (N,)``, the unnormalised log-potential
of each object being the referent; ``p(o | ref) = softmax(s)`` (Tell Me Dave's
probabilistic grounding of object references, Misra et al., RSS 2014 / IJRR 2016). It is
a sum of

* **noun** terms — ``log(C · p(category(o) | noun))``, the softmax over the noun's C
  category senses (weights ``S|couch|noun|sofa`` + seed / induced priors) as log-odds
  against chance, gathered per object;
* **adjective** terms — a mixture over the adjective's senses ``a`` (attribute values,
  left/right), ``log Σ_a p(a | word) exp(ev(o, a))``, with ``p(a | word)`` the softmax of
  its sense weights and ``ev`` = ``attr_match`` / ``attr_conflict`` with the object's
  attributes or ``lateral`` × its left/right position;
* **modifier** terms — ``rel_weight · log(ε + Σ_r p(r | word) Σ_l p(l | landmark) R[r, o, l])``:
  the probability that the object stands in the word's relation to the landmark, the landmark itself
  grounded recursively (``the cup next to the sink``) — plus the landmark phrase's best score
  ``max_l s_landmark(l)``, so a landmark's words count as much as a verb argument's;
* **salience** — closeness to the robot, being a small item (weights start at 0).

Everything per scene that does not depend on θ (attribute matrices, relation matrices,
category indices, affordances) is built once in :class:`SceneFeatures`. The same code
runs on numpy (fast path of ``ground``) and on torch (``utility``, differentiable) through
the tiny :class:`Ops` adapters (the torch one in :mod:`.torch_ops`), so both give the same
numbers.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from coactive_torch.language import features as lex_features
from coactive_torch.language.lexicon import LATERAL_SENSES, Lexicon
from coactive_torch.language.semantics import RELATIONS, Ref, Word
from coactive_torch.language.spatial import (
    footprint_distances,
    lateral_positions,
    relation_matrices,
)
from coactive_torch.world.scene import Scene

if TYPE_CHECKING:
    import torch

AFFORDANCES = (
    "pickable",
    "surface",
    "container",
    "openable",
    "switchable",
    "pourable",
    "receptacle",
)
LOG_EPS = 1e-3
"""ε in log(ε + P(relation)); a relation that does not hold costs about log ε ≈ −6.9."""

SenseTable = tuple[np.ndarray, np.ndarray]  # idx (K, C) int64, val (K, C) float64


class SceneFeatures:
    """Everything about a scene the grounding model needs, computed once.

    Args:
        scene: The scene.
        lexicon: The seed lexicon (its attribute vocabulary fixes the adjective senses).

    Attributes:
        ids: Object ids in scene order (index = object index).
        cat_index: (N,) index of each object's category in ``lexicon.vocab.categories``.
        afford: Affordance name → (N,) bool.
        disposal: (N,) bool, the objects whose category throws away what is put in it.
        adj_senses: The A adjective senses (attribute values, then ``@left``, ``@right``).
        attr_match, attr_conflict, lateral: (N, A) adjective-sense evidence per object.
        relations: (len(RELATIONS), N, N) spatial relation degrees.
        salience_idx, salience_val: (N, 2) salience features per object.
    """

    def __init__(self, scene: Scene, lexicon: Lexicon) -> None:
        self.scene = scene
        objs = scene.objects
        self.ids: list[str] = [o.id for o in objs]
        self.index: dict[str, int] = {oid: k for k, oid in enumerate(self.ids)}
        self.n = len(objs)
        cats = list(lexicon.vocab.categories)
        ci = {c: k for k, c in enumerate(cats)}
        self.cat_index = np.array([ci.get(o.category.key, 0) for o in objs], dtype=np.int64)
        self.afford = {a: np.array([o.is_(a) for o in objs], dtype=bool) for a in AFFORDANCES}
        self.afford["receptacle_or_support"] = self.afford["surface"] | self.afford["container"]
        self.disposal = np.array([o.category.disposal for o in objs], dtype=bool)
        senses = list(lexicon.attribute_values) + list(LATERAL_SENSES)
        self.adj_senses: tuple[str, ...] = tuple(senses)
        a_n = len(senses)
        self.attr_match = np.zeros((self.n, a_n))
        self.attr_conflict = np.zeros((self.n, a_n))
        self.lateral = np.zeros((self.n, a_n))
        for k, o in enumerate(objs):
            for a, v in enumerate(senses[: len(lexicon.attribute_values)]):
                kind = lexicon.attribute_of[v]
                if kind in o.attributes:
                    if o.attributes[kind] == v:
                        self.attr_match[k, a] = 1.0
                    else:
                        self.attr_conflict[k, a] = 1.0
        lat = lateral_positions(scene)
        self.lateral[:, senses.index("@left")] = lat
        self.lateral[:, senses.index("@right")] = -lat
        self.relations = relation_matrices(scene)
        self.distances = footprint_distances(scene)
        x, y, _ = scene.robot_start
        w, d = scene.size
        diag = max(float(np.hypot(w, d)), 1e-6)
        near = np.array(
            [1.0 - min(float(np.hypot(o.xy[0] - x, o.xy[1] - y)) / diag, 1.0) for o in objs]
        )
        item = np.array([1.0 if o.category.kind == "item" else 0.0 for o in objs])
        self.salience_idx = np.tile(
            np.array(
                [lex_features.g("sal_near_robot"), lex_features.g("sal_item")], dtype=np.int64
            ),
            (self.n, 1),
        )
        self.salience_val = np.stack([near, item], axis=1) if self.n else np.zeros((0, 2))
        self._torch: dict[str, torch.Tensor] = {}

    def tensor(self, name: str) -> torch.Tensor:
        """A per-scene numpy array as a float64/int64 torch tensor (cached, shared memory)."""
        t = self._torch.get(name)
        if t is None:
            import torch  # only the differentiable path needs it (grounding alone runs on numpy)

            t = torch.from_numpy(np.ascontiguousarray(getattr(self, name)))
            self._torch[name] = t
        return t


class Ops:
    """Array operations the grounding model needs (numpy flavour)."""

    def const(self, a: np.ndarray, name: str | None = None, sf: SceneFeatures | None = None):
        """Return ``a`` unchanged (numpy needs no conversion)."""
        return a

    def dot_rows(self, theta, idx: np.ndarray, val: np.ndarray):
        """(…, K) index/value rows → (…,) ``Σ_k θ[idx]·val``."""
        return (theta[idx] * val).sum(-1)

    def max(self, x, axis: int):
        """Maximum of ``x`` along ``axis``."""
        return x.max(axis=axis)

    def gather(self, x, idx: np.ndarray):
        """Entries ``x[idx]``."""
        return x[idx]

    def log(self, x):
        """Natural logarithm of ``x``."""
        return np.log(x)

    def softmax(self, x):
        """Softmax of the vector ``x``."""
        e = np.exp(x - x.max())
        return e / e.sum()

    def log_softmax(self, x):
        """Log-softmax of the vector ``x``."""
        m = x.max()
        return x - m - np.log(np.exp(x - m).sum())

    def logsumexp(self, x, axis: int):
        """Log-sum-exp of ``x`` along ``axis``."""
        m = x.max(axis=axis, keepdims=True)
        return (m + np.log(np.exp(x - m).sum(axis=axis, keepdims=True))).squeeze(axis)

    def matvec(self, m, v):
        """Matrix-vector product ``m @ v``."""
        return m @ v

    def zeros(self, n: int):
        """A float64 zero vector of length ``n``."""
        return np.zeros(n)


NUMPY_OPS = Ops()


class ReferenceModel:
    """Scores noun-phrase meanings against a scene's objects.

    Args:
        tables: ``(word, class, category)`` → its sense table (the grounder's cache).
    """

    def __init__(self, tables: Callable[[Word, str], SenseTable]) -> None:
        self.tables = tables

    def scores(
        self, ref: Ref, sf: SceneFeatures, theta, ops: Ops = NUMPY_OPS, cache: dict | None = None
    ):
        """``s: (N,)`` log-potentials of each object being the referent of ``ref``.

        Args:
            ref: The noun phrase (a pronoun gets zeros; decoding resolves it).
            sf: The scene's features.
            theta: (P,) weights — numpy for ``NUMPY_OPS``, a tensor for ``TORCH_OPS``.
            ops: The array backend.
            cache: Optional dict memoising results per ``ref`` (one θ, one backend).
        """
        if cache is None:
            cache = {}
        s = cache.get(ref)
        if s is not None:
            return s
        s = cache.get("<salience>")
        if s is None:
            s = cache["<salience>"] = (
                ops.dot_rows(theta, sf.salience_idx, sf.salience_val) if sf.n else ops.zeros(0)
            )
        if not ref.pronoun:
            for w in ref.nouns:
                s = s + self._word_term(
                    ("N", w.key, w.cls, w.seed), self.noun, w, sf, theta, ops, cache
                )
            for w in ref.adjs:
                s = s + self._word_term(
                    ("A", w.key, w.cls, w.seed), self.adjective, w, sf, theta, ops, cache
                )
            for m in ref.mods:
                land = self.scores(m.landmark, sf, theta, ops, cache)
                s = s + self.modifier(m.rel, land, sf, theta, ops)
        cache[ref] = s
        return s

    @staticmethod
    def _word_term(key: tuple, fn, w: Word, sf: SceneFeatures, theta, ops: Ops, cache: dict):
        """A noun's or adjective's (N,) term, memoised per word within one call."""
        v = cache.get(key)
        if v is None:
            v = cache[key] = fn(w, sf, theta, ops)
        return v

    def noun(self, w: Word, sf: SceneFeatures, theta, ops: Ops):
        """(N,) ``log(C · p(category(o) | w))``.

        The softmax over the noun's C category senses, as log-odds against chance (0 everywhere for
        a noun that has learned nothing).
        """
        if w.cls == "any":
            return ops.zeros(sf.n)
        idx, val = self.tables(w, "N")
        log_p = ops.log_softmax(ops.dot_rows(theta, idx, val))  # (C,)
        return ops.gather(log_p, sf.cat_index) + float(np.log(len(idx)))

    def adjective(self, w: Word, sf: SceneFeatures, theta, ops: Ops):
        """(N,) ``log Σ_a p(a | w) exp(ev[o, a])`` of adjective ``w`` — a mixture over its senses.

        ``p(a | w) = softmax`` of the sense weights; ``ev`` is the attribute / lateral
        evidence. A seed adjective puts almost all mass on its seed sense; an induced one
        spreads it, so it gains nothing until learning concentrates it.
        """
        idx, val = self.tables(w, "N/N")
        log_p = ops.log_softmax(ops.dot_rows(theta, idx, val))  # (A,)
        ev = (
            theta[lex_features.g("attr_match")] * ops.const(sf.attr_match, "attr_match", sf)
            + theta[lex_features.g("attr_conflict")]
            * ops.const(sf.attr_conflict, "attr_conflict", sf)
            + theta[lex_features.g("lateral")] * ops.const(sf.lateral, "lateral", sf)
        )  # (N, A)
        return ops.logsumexp(ev + log_p, axis=1)

    def modifier(self, w: Word, landmark, sf: SceneFeatures, theta, ops: Ops):
        """(N,) modifier term of each object.

        ``rel_weight · log(ε + Σ_r p(r | w) Σ_l p(l | landmark) R[r, o, l]) + max s_landmark``.
        """
        idx, val = self.tables(w, "(N\\N)/NP")
        p_r = ops.softmax(ops.dot_rows(theta, idx, val))  # (R,)
        p_l = ops.softmax(landmark)  # (N,)
        R = ops.const(sf.relations, "relations", sf)  # (R, N, N)
        prob = ops.matvec(p_r, ops.matvec(R, p_l))  # (N,)
        evidence = ops.max(landmark, axis=0)  # the landmark phrase's own best match
        return theta[lex_features.g("rel_weight")] * ops.log(prob + LOG_EPS) + evidence

    def explain(
        self, ref: Ref, sf: SceneFeatures, theta: np.ndarray, obj: int, cache: dict | None = None
    ) -> dict:
        """Which sense of each word in ``ref`` the object ``obj`` was matched with."""
        out: dict = {"nouns": [], "adjectives": [], "modifiers": []}
        scene = sf.scene
        for w in ref.nouns:
            lp = self.noun(w, sf, theta, NUMPY_OPS)
            out["nouns"].append(
                {
                    "word": w.key,
                    "sense": scene.objects[obj].category.key,
                    "p_sense": float(np.exp(lp[obj]) / len(self.tables(w, "N")[0])),
                    "seed": bool(w.seed),
                }
            )
        for w in ref.adjs:
            idx, val = self.tables(w, "N/N")
            log_p = NUMPY_OPS.log_softmax((theta[idx] * val).sum(-1))
            ev = (
                theta[lex_features.g("attr_match")] * sf.attr_match[obj]
                + theta[lex_features.g("attr_conflict")] * sf.attr_conflict[obj]
                + theta[lex_features.g("lateral")] * sf.lateral[obj]
            )
            a = int(np.argmax(log_p + ev))
            out["adjectives"].append(
                {
                    "word": w.key,
                    "sense": sf.adj_senses[a],
                    "p_sense": float(np.exp(log_p[a])),
                    "evidence": float(ev[a]),
                    "seed": bool(w.seed),
                }
            )
        for m in ref.mods:
            land = self.scores(m.landmark, sf, theta, NUMPY_OPS, cache)
            idx, val = self.tables(m.rel, "(N\\N)/NP")
            p_r = NUMPY_OPS.softmax((theta[idx] * val).sum(-1))
            p_l = NUMPY_OPS.softmax(land)
            per_r = sf.relations[:, obj, :] @ p_l  # (R,)
            r = int(np.argmax(p_r * per_r))
            best_l = int(np.argmax(p_l))
            out["modifiers"].append(
                {
                    "word": m.rel.key,
                    "sense": RELATIONS[r],
                    "p_sense": float(p_r[r]),
                    "landmark": sf.ids[best_l],
                    "p_landmark": float(p_l[best_l]),
                    "p_relation": float(per_r[r]),
                }
            )
        return out
