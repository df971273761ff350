"""``LanguageGrounder``: the TellMeDave-style grounding module with θ_lang as a torch parameter.

The grounding pipeline itself is :class:`~coactive_torch.language.core.GroundingCore` (numpy);
this module adds the learnable weights, their projection, checkpoints and the differentiable
utility:

``U_lang(x, y) = max_{d, g : out(d, g) = y} S_θ(x, d, g)`` (forced decoding,
:mod:`.forced`). If no derivation in the (widened) beam yields ``y`` exactly, the fallback is
the *best partial match*: the candidate ``c`` with the smallest token edit distance to ``y``
(ties: higher score), and ``U = S_θ(c) − FALLBACK_PENALTY · Lev(out(c), y)``. The penalty is a
constant, so the gradient is that of ``S_θ(c)``.
"""

from __future__ import annotations

from collections.abc import Sequence
from contextlib import AbstractContextManager

import numpy as np
import torch
from torch import nn

from coactive_torch.data.instructions import Task
from coactive_torch.errors import CheckpointError
from coactive_torch.language import features as lex_features
from coactive_torch.language.chart import ParseConfig
from coactive_torch.language.core import (  # noqa: F401  (re-exported)
    MEMO_SIZE,
    Grounding,
    GroundingCore,
    GroundingResult,
)
from coactive_torch.language.decode import DecodeConfig
from coactive_torch.language.torch_ops import TORCH_OPS
from coactive_torch.world.categories import Vocabulary
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action

STATE_VERSION = 1


class LanguageGrounder(GroundingCore, nn.Module):
    """Grammar-based language grounding with learnable θ_lang.

    Args:
        vocab: The category vocabulary (default: ``coactive_torch/scenes/categories.yaml``).
        parse: Chart beam sizes for ``ground``.
        decode: Decoder beam sizes for ``ground``.
        lexical_prior: ``"wordnet"``: words outside the lexicon get WordNet relations and
            spelling neighbours as sense features (:mod:`.lexical_prior`); ``None``: only
            character similarity and head words.
        wordnet_dir: The WordNet 3.0 database (default: Debian's ``/usr/share/wordnet``).
        abstain: Act on nothing that is not understood or breaks a precondition (``False``: the
            best-scoring reading is acted on, whatever it is; ``understood`` is still reported).
        denominal: Read a noun in a verb's place as *put the object in/on what it names*.
        noun_template: Give every unknown noun the template weights ``T|noun|category``, one
            per category and shared by all unknown nouns: what unknown words have tended to
            name (``False``: an unknown noun's category rests on its own word, its spelling and
            the lexical prior alone).
        global_radius: How far an update may move a global weight from its prior (weight
            units; ``None``: no limit). See :meth:`project_parameters_`.
        keep_signs: Keep every global weight on its prior's side of 0 (see
            :func:`~coactive_torch.language.features.global_bounds`).

    Attributes:
        theta: (G + H,) float64 parameter θ_lang, all zeros at the start: the deviation of
            the named global weights (first G) and the hashed lexical table (see
            :mod:`coactive_torch.language.features`) from their priors.
        prior: (G,) buffer — the seed grammar's starting values of the global weights.
        scale: (G,) buffer — global weights are ``prior + scale ⊙ θ[:G]`` (scale < 1, so one
            update cannot wreck the seed grammar); lexical entries are ``θ[G:]`` directly.
    """

    def __init__(
        self,
        vocab: Vocabulary | None = None,
        *,
        parse: ParseConfig | None = None,
        decode: DecodeConfig | None = None,
        lexical_prior: str | None = "wordnet",
        wordnet_dir: str | None = None,
        abstain: bool = True,
        denominal: bool = True,
        noun_template: bool = True,
        global_radius: float | None = lex_features.GLOBAL_RADIUS,
        keep_signs: bool = True,
    ) -> None:
        nn.Module.__init__(self)
        self._init_core(
            vocab,
            parse=parse,
            decode=decode,
            lexical_prior=lexical_prior,
            wordnet_dir=wordnet_dir,
            abstain=abstain,
            denominal=denominal,
            noun_template=noun_template,
        )
        # θ_lang: deviations from the seed grammar's priors, all starting at 0.
        self.theta = nn.Parameter(
            torch.zeros(lex_features.G + lex_features.HASH_SIZE, dtype=torch.float64)
        )
        self.register_buffer(
            "prior", torch.from_numpy(lex_features.initial_theta()[: lex_features.G].copy())
        )
        self.register_buffer(
            "scale", torch.from_numpy(lex_features.theta_scale()[: lex_features.G].copy())
        )
        if global_radius is not None and not float(global_radius) >= 0:
            raise ValueError(f"global_radius must be >= 0 or null, got {global_radius!r}")
        self.global_radius = None if global_radius is None else float(global_radius)
        self.keep_signs = bool(keep_signs)
        lo, hi = lex_features.global_bounds(self.global_radius, keep_signs=self.keep_signs)
        # Bounds of θ[:G] itself (w = prior + scale ⊙ θ, scale > 0 except on the padding slot).
        s = lex_features.theta_scale()[: lex_features.G]
        w0 = lex_features.initial_theta()[: lex_features.G]
        with np.errstate(divide="ignore", invalid="ignore"):
            t_lo = np.where(s > 0, (lo - w0) / s, 0.0)
            t_hi = np.where(s > 0, (hi - w0) / s, 0.0)
        self._theta_bounds = (torch.from_numpy(t_lo), torch.from_numpy(t_hi))
        self._wbuf: tuple[tuple, np.ndarray] | None = None  # (stamp, effective weights)
        self._content: tuple[tuple, bytes] | None = None  # (stamp, digest)

    # ------------------------------------------------------------ persistence
    def get_extra_state(self) -> dict:
        """Layout of θ (plain JSON-able data) so a mismatched checkpoint fails clearly."""
        return {
            "version": STATE_VERSION,
            "globals": list(lex_features.GLOBAL_NAMES),
            "hash_size": lex_features.HASH_SIZE,
        }

    def set_extra_state(self, state: dict) -> None:
        """Check that a loaded θ has this module's layout.

        Raises:
            CheckpointError: if the feature layout differs.
        """
        if (
            not isinstance(state, dict)
            or state.get("hash_size") != lex_features.HASH_SIZE
            or list(state.get("globals", [])) != list(lex_features.GLOBAL_NAMES)
        ):
            raise CheckpointError(
                "language grounder checkpoint has a different θ layout (expected "
                f"{len(lex_features.GLOBAL_NAMES)} globals and {lex_features.HASH_SIZE} hashed "
                "slots)"
            )

    def project_parameters_(self) -> None:
        """Π: clamp the global weights into their box (in place); a no-op inside it.

        The co-active update is a projected perceptron step θ ← Π(θ + η Δθ). Its targets come
        from inverse-mapped corrections, which are often partial (an edit that adds the first
        steps of a longer task) or wrong (a click near another object); derivations of such
        targets skip words or read a relation backwards, and unprojected steps compound into
        weights that skip everything. The box (:func:`~.features.global_bounds`) is convex, so
        the averaged θ stays inside it.
        """
        lo, hi = self._theta_bounds
        g = lex_features.G
        with torch.no_grad():
            head = self.theta[:g]
            if bool(((head < lo) | (head > hi)).any()):
                head.copy_(torch.maximum(torch.minimum(head, hi), lo))

    def weights(self) -> torch.Tensor:
        """Effective weights ``w``: (P,), differentiable in θ_lang.

        The G globals are ``prior + scale ⊙ θ[:G]``, the hashed table is ``θ[G:]`` itself.
        """
        g = lex_features.G
        return torch.cat((torch.addcmul(self.prior, self.scale, self.theta[:g]), self.theta[g:]))

    def _weights_np(self) -> np.ndarray:
        """The effective weights as numpy (no graph; read-only).

        Refreshed only after a write to θ, the priors or the scales (their versions, identities and
        storage, as :meth:`content_key`).
        """
        if self._wbuf is None or not self._unwritten(self._wbuf[0]):
            th = self.theta.detach().numpy()
            w = th.copy()
            g = lex_features.G
            w[:g] = self.prior.numpy() + self.scale.numpy() * th[:g]
            w.setflags(write=False)
            self._wbuf = (self._stamp(), w)
        return self._wbuf[1]

    def _stamp(self) -> tuple[tuple, tuple]:
        """The tensors ``ground`` reads and their write state (see :meth:`_unwritten`)."""
        tensors = (self.theta, self.prior, self.scale)
        return tensors, tuple((t._version, t.data_ptr()) for t in tensors)

    def _unwritten(self, stamp: tuple[tuple, tuple]) -> bool:
        """Whether nothing was written to θ, the priors or the scales since ``stamp`` was taken."""
        # Torch bumps a tensor's version on every in-place write (updates, averaging, loading);
        # a new tensor, or new storage swapped in through ``.data``, changes identity or pointer.
        tensors, versions = self._stamp()
        return versions == stamp[1] and all(a is b for a, b in zip(stamp[0], tensors, strict=True))

    def named_globals(self) -> dict[str, float]:
        """Current effective values of the named global weights."""
        t = self._weights_np()
        return {n: float(t[i]) for i, n in enumerate(lex_features.GLOBAL_NAMES)}

    def content_key(self) -> bytes:
        """A digest of everything ``ground`` reads besides its arguments.

        θ_lang, the priors and scales, the vocabulary and the parse/decode beams (recomputed only
        after a write).
        """
        c = self._content
        if c is None or not self._unwritten(c[0]):
            stamp = self._stamp()
            h = self._config_digest()
            for t in stamp[0]:
                h.update(np.ascontiguousarray(t.detach().numpy()))
            self._content = c = (stamp, h.digest())
        return c[1]

    def no_grad(self) -> AbstractContextManager:
        """A block in which reading θ_lang records no graph."""
        return torch.no_grad()

    def utility(self, task: Task, ctx: SceneContext, sequence: Sequence[Action]) -> torch.Tensor:
        """U_lang(x, y, scene): a 0-dim tensor, differentiable in θ_lang, for any ``sequence``.

        ``U = max`` over derivations and groundings yielding exactly ``sequence`` of the
        score ``S_θ`` (forced decoding with widened beams). If none does, the best partial
        match: the candidate nearest in token edit distance (ties: higher score), minus
        :data:`~.forced.FALLBACK_PENALTY` per edit (a constant: the gradient is that candidate's).
        """
        return self.utilities(task, ctx, [sequence])[0]

    def utilities(
        self,
        task: Task,
        ctx: SceneContext,
        sequences: Sequence[Sequence[Action]],
        *,
        details: bool = False,
    ):
        """U_lang of several sequences of one instruction: ``(B,)`` tensor (one parse shared).

        Args:
            task: The instruction the sequences would carry out.
            ctx: The scene context the sequences are grounded in.
            sequences: The action sequences to score.
            details: Also return, per sequence, whether a derivation yields it exactly.
        """
        results, sf = self._forced_many(task, ctx, [tuple(s) for s in sequences])
        w = self.weights()
        cache_t: dict = {}
        out = [
            cand.recipe.evaluate(w, sf, self.refs, TORCH_OPS, cache_t) + offset
            for cand, offset in results
        ]
        u = torch.stack(out) if out else torch.zeros(0, dtype=torch.float64)
        if details:
            return u, [offset == 0.0 for _, offset in results]
        return u
