"""The correction app: a person teaches the robot through the browser.

:mod:`.session` (the interaction service: one learner, corrections one at a time, θ versions),
:mod:`.http_api` (the page and the JSON API), :mod:`.service` (building it, restarting from
checkpoint + store), :mod:`.app` (the Hydra app, ``python -m coactive_torch.serve``). The
store is :mod:`coactive_torch.feedback.store`; replay is :mod:`coactive_torch.learning.replay`.

The page (``static/``) is a top-down canvas in plain HTML, JavaScript and CSS, served by the
server itself: no build step, no CDN, nothing downloaded at run time. A 3-D view (viser) was
the alternative; it was not chosen because every edit a person can make moves the base in the
floor plane (:mod:`coactive_torch.feedback.edits`), so the top-down view shows exactly what is
edited, and it adds no dependency, no websocket client and nothing that needs a GPU in a
headless browser. The edited trajectory the page draws is the server's own preview (the code
that then learns from it), never a re-implementation in JavaScript.
"""
