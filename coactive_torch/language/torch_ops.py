"""The grounding model's array operations on torch tensors (differentiable in θ_lang).

:class:`~coactive_torch.language.grounding.Ops` on numpy is the fast path of ``ground``; these
give the same numbers with a graph, for ``U_lang`` and its gradient.
"""

from __future__ import annotations

import numpy as np
import torch

from coactive_torch.language.grounding import Ops, SceneFeatures


class TorchOps(Ops):
    """The same operations on torch tensors (differentiable in θ)."""

    def const(self, a: np.ndarray, name: str | None = None, sf: SceneFeatures | None = None):
        """``a`` as a tensor (the scene's tensor ``name`` when ``sf`` is given)."""
        if name is not None and sf is not None:
            return sf.tensor(name)
        return torch.from_numpy(np.ascontiguousarray(a))

    def dot_rows(self, theta, idx: np.ndarray, val: np.ndarray):
        """Per row, the dot product of ``theta[idx]`` with ``val``."""
        return (theta[torch.from_numpy(idx)] * torch.from_numpy(val)).sum(-1)

    def max(self, x, axis: int):
        """Maximum of ``x`` along ``axis``."""
        return x.max(dim=axis).values

    def gather(self, x, idx: np.ndarray):
        """Entries ``x[idx]``."""
        return x[torch.from_numpy(idx)]

    def log(self, x):
        """Natural logarithm of ``x``."""
        return torch.log(x)

    def softmax(self, x):
        """Softmax of the vector ``x``."""
        return torch.softmax(x, dim=0)

    def log_softmax(self, x):
        """Log-softmax of the vector ``x``."""
        return torch.log_softmax(x, dim=0)

    def logsumexp(self, x, axis: int):
        """Log-sum-exp of ``x`` along ``axis``."""
        return torch.logsumexp(x, dim=axis)

    def matvec(self, m, v):
        """Matrix-vector product ``m @ v``."""
        return m @ v

    def zeros(self, n: int):
        """A float64 zero vector of length ``n``."""
        return torch.zeros(n, dtype=torch.float64)


TORCH_OPS = TorchOps()
