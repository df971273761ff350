"""The page in a real browser: headless Chromium (the system's) driven by Playwright.

Loads the page, grounds an instruction, drags a stop with the mouse, submits, and checks that
the store holds that correction and θ changed. Saves the screenshot the README shows.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import torch

from coactive_torch.feedback.store import FeedbackStore
from tests.serve_helpers import TOKEN, running_server, store_file

CHROMIUM = Path("/usr/bin/chromium")
ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
SCREENSHOT = Path(__file__).resolve().parents[1] / "docs" / "serve.png"


def planner_theta(service) -> torch.Tensor:
    with service.session.lock:
        return torch.cat(
            [p.detach().reshape(-1).clone() for p in service.session.learner.planner.parameters()]
        )


@pytest.mark.slow
def test_a_drag_in_the_browser_is_learned_and_stored(tmp_path, dataset):
    if not CHROMIUM.is_file() or shutil.which("chromium") is None:
        pytest.skip("no /usr/bin/chromium (apt-get install -y chromium)")
    sync_api = pytest.importorskip("playwright.sync_api")
    ins = next(i for i in dataset.train if i.task.id == "tr_002")
    store = store_file(tmp_path)
    with running_server(store, dataset) as (server, service), sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        try:
            page = browser.new_page(viewport={"width": 1200, "height": 760})
            errors: list[str] = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(f"{server.url}#token={TOKEN}")
            page.wait_for_selector("#scene option[value='bedroom_01']", state="attached")
            page.select_option("#scene", "bedroom_01")
            page.wait_for_function(
                "window.coactive.state.scene && window.coactive.state.scene.id === 'bedroom_01'"
            )
            page.fill("#text", ins.task.text)
            page.click("#ground")
            page.wait_for_selector("canvas[data-interaction]")
            shown_id = page.get_attribute("canvas", "data-interaction")
            assert "NAVIGATE(lamp_2)" in page.inner_text("#sequence")
            before = planner_theta(service)

            def drag_first_stop(dx_px: float) -> None:
                x, y = page.evaluate(
                    "window.coactive.toPage(...window.coactive.state.shown.stops[0])"
                )
                page.mouse.move(x, y)
                page.mouse.down()
                page.mouse.move(x + dx_px, y + 5, steps=8)
                page.mouse.up()
                page.wait_for_function("window.coactive.state.edited !== null")

            drag_first_stop(45)
            assert page.get_attribute("canvas", "data-edits") == "1"
            page.click("#submit")
            page.wait_for_selector("#result:not([hidden])")
            result = page.inner_text("#result")
            assert "planner" in result and "θ version 1" in result
            assert page.get_attribute("canvas", "data-interaction") != shown_id  # the next one
            # A second drag, previewed, for the picture: shown (red), edited (green), last result.
            drag_first_stop(-40)
            SCREENSHOT.parent.mkdir(exist_ok=True)
            page.screenshot(path=str(SCREENSHOT))
            # Undo takes the edit back (the robot's trajectory alone again); then accept it.
            page.click("#undo")
            page.wait_for_selector("canvas[data-edits='0']")
            assert page.is_disabled("#submit") and not page.is_disabled("#accept")
            accepted_id = page.get_attribute("canvas", "data-interaction")
            page.click("#accept")
            page.wait_for_function(
                "document.getElementById('status').textContent.startsWith('accepted')"
            )
            assert not errors, errors
        finally:
            browser.close()
        after = planner_theta(service)
    assert not torch.equal(before, after)
    reader = FeedbackStore(url=store)
    try:
        events = list(reader.events())
        corr = [e.record for e in events if e.kind == "correction"]
    finally:
        reader.close()
    assert len(corr) == 1 and corr[0].interaction == shown_id
    assert corr[0].edits[0]["op"] == "drag_stop" and corr[0].edits[0]["stop"] == 0
    assert corr[0].edits[0]["delta"][0] > 0.1 and corr[0].update["applied"] is True
    assert [e.record.interaction for e in events if e.kind == "accept"] == [accepted_id]
