"""Helpers for the serve tests: an in-process server and a small JSON client."""

from __future__ import annotations

import http.client
import json
import logging
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from coactive_torch.world.paths import CONF_DIR

TOKEN = "test-token-0123456789abcdef"


def configs(store: str, **overrides: Any) -> tuple[dict, dict]:
    """(serve config, training config), composed from the shipped files."""
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        train = OmegaConf.to_container(compose(config_name="config"), resolve=True)
        serve = OmegaConf.to_container(
            compose(config_name="serve", overrides=[f"store={store}"]), resolve=True
        )
    serve.update(overrides)
    return serve, train


@contextmanager
def running_server(
    store: str, dataset, *, token: str = TOKEN, **overrides: Any
) -> Iterator[tuple[Any, Any]]:
    """(ApiServer, Service) serving on a free loopback port in a thread."""
    from coactive_torch.serve.http_api import ApiServer
    from coactive_torch.serve.service import open_service

    serve, train = configs(store, **overrides)
    log = logging.getLogger("test.serve")
    service = open_service(serve, train_config=train, dataset=dataset, logger=log)
    server = ApiServer(("127.0.0.1", 0), session=service.session, token=token, logger=log)
    thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.05})
    thread.start()
    try:
        yield server, service
    finally:
        server.shutdown()
        server.server_close()
        thread.join()
        service.close()


class Client:
    """JSON over one HTTP connection (a browser tab, a script)."""

    def __init__(self, port: int, token: str | None = TOKEN) -> None:
        self.port = port
        self.token = token

    def request(
        self, method: str, path: str, body: Any = None, *, raw: bytes | None = None, headers=None
    ) -> tuple[int, Any]:
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
        hdrs = {"Content-Type": "application/json", **(headers or {})}
        if self.token is not None:
            hdrs["Authorization"] = f"Bearer {self.token}"
        data = raw if raw is not None else (None if body is None else json.dumps(body).encode())
        try:
            conn.request(method, path, body=data, headers=hdrs)
            resp = conn.getresponse()
            payload = resp.read()
        finally:
            conn.close()
        ctype = resp.getheader("Content-Type", "")
        return resp.status, json.loads(payload) if "json" in ctype else payload

    def get(self, path: str) -> tuple[int, Any]:
        return self.request("GET", path)

    def post(self, path: str, body: Any = None, **kw) -> tuple[int, Any]:
        return self.request("POST", path, {} if body is None and "raw" not in kw else body, **kw)


def store_file(tmp: Path) -> str:
    return str(tmp / "feedback.sqlite")
