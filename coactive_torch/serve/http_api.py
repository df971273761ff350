"""The HTTP server: the page, its static files and the JSON API.

The standard library's ``ThreadingHTTPServer``: the learner serialises every write anyway
(one lock), so an asynchronous framework would buy nothing, and no dependency is added. Each
request runs in its own thread; reads (health, scenes, a preview) do not wait for a write's
lock longer than it takes to look an interaction up.

Routes::

    GET  /                                   the page
    GET  /static/NAME                        its script and style
    GET  /api/health                         {"ok", "theta_version", "corrections"}
    GET  /api/scenes                         [{"id", "room_type"}, ...]
    GET  /api/scenes/ID                      one scene's geometry and instructions
    POST /api/interactions                   {"scene", "text"} → a shown trajectory
    POST /api/interactions/ID/preview        {"edits"} → the edited trajectory (nothing stored)
    POST /api/interactions/ID/correction     {"edits"} → the decomposition, θ version, next
    POST /api/interactions/ID/accept         {} → recorded

Every POST needs ``Authorization: Bearer TOKEN``. Errors are ``{"error": "..."}`` with the
status: 400 bad field, 401 token, 404 unknown, 409 already answered, 413 body too large.
"""

from __future__ import annotations

import hmac
import json
import logging
import re
from collections.abc import Callable
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from typing import Any

from coactive_torch.serve.session import ApiError, InteractionSession

MAX_BODY = 64 * 1024
"""Largest request body (bytes)."""
DRAIN_LIMIT = 4 * 2**20
"""Largest refused body still read to the end before answering 413."""
STATIC = {
    "index.html": "text/html; charset=utf-8",
    "app.js": "text/javascript; charset=utf-8",
    "style.css": "text/css; charset=utf-8",
}
ACTION = re.compile(r"/api/interactions/([0-9a-f]{1,64})/(correction|accept|preview)")
SCENE = re.compile(r"/api/scenes/([^/]+)")


def static_file(name: str) -> bytes:
    """A file of the page (package data under ``serve/static``)."""
    return resources.files("coactive_torch.serve").joinpath("static", name).read_bytes()


class ApiServer(ThreadingHTTPServer):
    """The server: an :class:`InteractionSession` behind the routes above.

    Args:
        address: (host, port); port 0 picks a free one.
        session: The interaction service.
        token: The bearer token every POST must carry.
        logger: Where requests are logged.
    """

    daemon_threads = True
    allow_reuse_address = True

    def __init__(
        self,
        address: tuple[str, int],
        *,
        session: InteractionSession,
        token: str,
        logger: logging.Logger,
    ) -> None:
        self.session = session
        self.token = token
        self.log = logger
        super().__init__(address, Handler)

    @property
    def url(self) -> str:
        """``http://HOST:PORT/``."""
        host, port = self.server_address[:2]
        return f"http://{host}:{port}/"


class Handler(BaseHTTPRequestHandler):
    """One request."""

    server: ApiServer
    protocol_version = "HTTP/1.1"

    def log_message(self, format: str, *args: Any) -> None:
        """Requests go to the server's logger, not stderr."""
        self.server.log.debug("%s " + format, self.address_string(), *args)

    # --------------------------------------------------------------- replies
    def _send(self, status: int, body: bytes, content_type: str) -> None:
        self.send_response(status)
        self.send_header("Content-Type", content_type)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        self.wfile.write(body)

    def _json(self, status: int, obj: Any) -> None:
        body = json.dumps(obj, allow_nan=False).encode()
        self._send(status, body, "application/json")

    def _error(self, status: int, message: str) -> None:
        self._json(status, {"error": message})

    # ---------------------------------------------------------------- routes
    def do_GET(self) -> None:
        """Health, scenes, the page."""
        self._answer(self.path.split("?", 1)[0].split("#", 1)[0], self._get)

    def do_POST(self) -> None:
        """Interactions, corrections, accepts, previews."""
        self._answer(self.path.split("?", 1)[0], self._post)

    def _answer(self, path: str, route: Callable[[str], None]) -> None:
        """Run ``route(path)``; a refusal or an unforeseen failure still answers, as JSON."""
        try:
            route(path)
        except ApiError as exc:
            self._error(exc.status, str(exc))
        except Exception as exc:  # an unforeseen failure must still answer, not hang the client
            self.server.log.exception("request %s failed", path)
            self._error(500, f"internal error: {type(exc).__name__}: {exc}")

    def _get(self, path: str) -> None:
        s = self.server.session
        if path in ("/", "/index.html"):
            self._send(200, static_file("index.html"), STATIC["index.html"])
        elif path.startswith("/static/") and path[len("/static/") :] in STATIC:
            name = path[len("/static/") :]
            self._send(200, static_file(name), STATIC[name])
        elif path == "/api/health":
            self._json(200, s.health())
        elif path == "/api/scenes":
            self._json(200, {"scenes": s.scenes()})
        elif m := SCENE.fullmatch(path):
            self._json(200, s.scene(m.group(1)))
        else:
            self._error(404, f"path: no such resource {path!r}")

    def _post(self, path: str) -> None:
        body = self._body()
        self._authorise()
        s = self.server.session
        if path == "/api/interactions":
            payload = self._object(body)
            self._json(200, s.show(payload.get("scene"), payload.get("text")))
            return
        m = ACTION.fullmatch(path)
        if m is None:
            raise ApiError(404, f"path: no such resource {path!r}")
        iid, action = m.groups()
        payload = self._object(body) if body.strip() or action != "accept" else {}
        if action == "accept":
            self._json(200, s.accept(iid))
        else:
            if "edits" not in payload:
                raise ApiError(400, "edits: missing (a list of edits)")
            run = s.correct if action == "correction" else s.preview
            self._json(200, run(iid, payload["edits"]))

    def _not_allowed(self) -> None:
        self.send_response(405)
        body = json.dumps({"error": f"method: {self.command} is not allowed (GET or POST)"})
        self.send_header("Allow", "GET, POST")
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(body)))
        self.close_connection = True
        self.end_headers()
        self.wfile.write(body.encode())

    do_PUT = do_DELETE = do_PATCH = _not_allowed

    def _body(self) -> bytes:
        length = self.headers.get("Content-Length")
        if length is None:
            if self.headers.get("Transfer-Encoding"):
                self.close_connection = True
                raise ApiError(411, "Content-Length: required (no chunked bodies)")
            return b""
        try:
            n = int(length)
        except ValueError:
            self.close_connection = True
            raise ApiError(400, f"Content-Length: not a number: {length!r}") from None
        if n < 0:
            self.close_connection = True
            raise ApiError(400, f"Content-Length: negative: {n}")
        if n > MAX_BODY:
            # Drained (up to a bound) so the client, still sending, reads the 413 instead of
            # a reset connection; then the connection is closed.
            self.close_connection = True
            if n <= DRAIN_LIMIT:
                self.rfile.read(n)
            raise ApiError(413, f"body: {n} bytes; at most {MAX_BODY}")
        return self.rfile.read(n)

    def _authorise(self) -> None:
        given = self.headers.get("Authorization", "")
        scheme, _, token = given.partition(" ")
        if scheme != "Bearer" or not token:
            raise ApiError(401, "Authorization: missing (expected 'Bearer TOKEN')")
        if not hmac.compare_digest(token.strip().encode(), self.server.token.encode()):
            raise ApiError(401, "Authorization: wrong token")

    @staticmethod
    def _object(body: bytes) -> dict[str, Any]:
        try:
            payload = json.loads(body.decode("utf-8"), parse_constant=_no_constant)
        except (UnicodeDecodeError, ValueError) as exc:
            raise ApiError(400, f"body: not valid JSON ({exc})") from None
        if not isinstance(payload, dict):
            raise ApiError(400, f"body: expected a JSON object, got {type(payload).__name__}")
        return payload


def _no_constant(name: str) -> Any:
    # JSON has no NaN or Infinity; Python's parser accepts them unless told otherwise.
    raise ValueError(f"{name} is not a JSON number")
