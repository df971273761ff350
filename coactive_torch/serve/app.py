"""``python -m coactive_torch.serve``: the correction app (Hydra; ``conf/serve.yaml``).

Examples::

    python -m coactive_torch.serve                                   # loopback, feedback.sqlite
    python -m coactive_torch.serve checkpoint=checkpoints/coactive/seed0 store=lab.sqlite port=8765

Prints exactly one line on stdout, ``serving http://HOST:PORT/``, once it accepts
connections; a token it made is shown once on stderr, inside the page's URL
(``http://HOST:PORT/#token=...``: a fragment, never sent in a request). On SIGTERM or Ctrl-C
it finishes the request in progress, checkpoints the learner and exits 0.
"""

from __future__ import annotations

import logging
import signal
import sys

import hydra
import torch
from omegaconf import DictConfig, OmegaConf

from coactive_torch.config_schema import HydraApp, ServeConfig, check_config
from coactive_torch.errors import CheckpointError, DataError
from coactive_torch.feedback.store.database import StoreError
from coactive_torch.world.paths import CONF_DIR as PACKAGED_CONF_DIR

CONF_DIR = str(PACKAGED_CONF_DIR)
APP = HydraApp()
LOG = logging.getLogger("coactive_torch.serve")


def _interrupt(_signum, _frame) -> None:
    raise KeyboardInterrupt


def serve(cfg: DictConfig, train_config: dict | None, *, logger: logging.Logger) -> None:
    """Open the service ``cfg`` describes and serve until SIGTERM or Ctrl-C."""
    from coactive_torch.serve.http_api import ApiServer
    from coactive_torch.serve.service import open_service
    from coactive_torch.serve.token import is_loopback, resolve_token

    torch.set_num_threads(1)
    plain = OmegaConf.to_container(cfg, resolve=True)
    if plain["token"] is None and not is_loopback(plain["host"]):
        # Refused before the learner is built: a mistake here should cost no waiting.
        raise ValueError(
            f"token: binding to {plain['host']!r} (not loopback) needs an explicit token=...; "
            "the server will not make one up for a network address"
        )
    service = open_service(plain, train_config=train_config, logger=logger)
    try:
        token, made = resolve_token(
            plain["token"], host=plain["host"], token_file=service.token_file
        )
        server = ApiServer(
            (plain["host"], int(plain["port"])),
            session=service.session,
            token=token,
            logger=logger,
        )
    except BaseException:
        service.close()
        raise
    previous = signal.signal(signal.SIGTERM, _interrupt)
    try:
        print(f"serving {server.url}", flush=True)
        if made:
            print(
                f"open {server.url}#token={token}  (token kept in {service.token_file}, mode 0600)",
                file=sys.stderr,
                flush=True,
            )
        server.serve_forever(poll_interval=0.2)
    except KeyboardInterrupt:
        logger.info("shutting down")
    finally:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        server.server_close()
        service.close()
        signal.signal(signal.SIGTERM, previous)


@hydra.main(version_base="1.3", config_path=CONF_DIR, config_name="serve")
def _hydra_main(cfg: DictConfig) -> None:
    APP.started()
    try:
        check_config(cfg, ServeConfig, source="<command line>")
        train_config = None
        if cfg.checkpoint is None:
            # A fresh learner: the training defaults (conf/config.yaml), composed by the same
            # Hydra that composed this app's config.
            train_config = OmegaConf.to_container(hydra.compose(config_name="config"), resolve=True)
            train_config.pop("hydra", None)
        serve(cfg, train_config, logger=LOG)
    except (DataError, CheckpointError, StoreError, ValueError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)


def main() -> None:
    """Console entry point."""
    APP.run(_hydra_main)
