"""coactive_torch: co-active learning of a language-to-trajectory robot pipeline.

Sub-packages name the pipeline's parts: ``world`` (robot, scenes, pybullet),
``data`` (instruction dataset), ``language`` (grounding), ``planning`` (trajectories),
``feedback`` (simulated users), ``attribution`` (credit assignment), ``learning``
(updates and the loop) and ``metrics``.
"""

__version__ = "0.1.0"

# The shipped configs name their structured schemas in their defaults lists, so the schemas
# are registered with Hydra whenever the package is imported (not only by the entry points):
# a script or test that composes coactive_torch/conf itself finds them too.
from coactive_torch import config_schema as _config_schema  # noqa: F401
