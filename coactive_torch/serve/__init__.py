"""The correction app: a person teaches the robot through the browser.

:mod:`.session` (the interaction service: one learner, corrections one at a time, θ versions),
:mod:`.http_api` (the page and the JSON API), :mod:`.service` (building it, restarting from
checkpoint + store), :mod:`.app` (the Hydra app, ``python -m coactive_torch.serve``). The
store is :mod:`coactive_torch.feedback.store`; replay is :mod:`coactive_torch.learning.replay`.
"""
