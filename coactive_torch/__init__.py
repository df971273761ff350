"""coactive_torch: co-active learning of a language-to-trajectory robot pipeline.

Sub-packages name the pipeline's parts: ``world`` (robot, scenes, pybullet),
``data`` (instruction dataset), ``language`` (grounding), ``planning`` (trajectories),
``feedback`` (simulated users), ``attribution`` (credit assignment), ``learning``
(updates and the loop) and ``metrics``.
"""

__version__ = "0.1.0"
