"""The bearer token every write needs: given, or made once and kept in a 0600 file."""

from __future__ import annotations

import ipaddress
import os
import re
import secrets
from pathlib import Path

TOKEN = re.compile(r"[A-Za-z0-9_-]{16,256}")
"""What a token may look like (URL-safe, at least 16 characters)."""


def is_loopback(host: str) -> bool:
    """Whether ``host`` is reachable from this machine only."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def resolve_token(given: str | None, *, host: str, token_file: Path) -> tuple[str, bool]:
    """The token to require and whether it was made here (then the caller shows it once).

    A token made here is written to ``token_file`` (mode 0600) and reused by the next start,
    so a page opened before a restart keeps working.

    Raises:
        ValueError: a non-loopback ``host`` without an explicit token (anyone on the network
            could read the page's URL), or a malformed token.
    """
    if given is not None:
        if not TOKEN.fullmatch(given):
            raise ValueError(
                "token: expected 16 to 256 letters, digits, '_' or '-' "
                f"(got {len(given)} characters)"
            )
        return given, False
    if not is_loopback(host):
        raise ValueError(
            f"token: binding to {host!r} (not loopback) needs an explicit token=...; "
            "the server will not make one up for a network address"
        )
    if token_file.is_file():
        old = token_file.read_text(encoding="utf-8").strip()
        if TOKEN.fullmatch(old):
            os.chmod(token_file, 0o600)
            return old, True
    token = secrets.token_urlsafe(24)
    token_file.parent.mkdir(parents=True, exist_ok=True)
    tmp = token_file.with_name(token_file.name + ".tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    try:
        os.fchmod(fd, 0o600)
        os.write(fd, (token + "\n").encode())
        os.fsync(fd)
    finally:
        os.close(fd)
    os.replace(tmp, token_file)
    return token, True
