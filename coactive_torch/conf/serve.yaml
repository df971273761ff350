# python -m coactive_torch.serve [checkpoint=PATH] [store=FILE|URL] [port=N]
# A person corrects the robot in the browser; every event goes to the feedback store.
defaults:
  - serve_schema          # types and keys (coactive_torch/config_schema.py)
  - _self_
checkpoint: null          # start from a training checkpoint (file or directory); null = a fresh
                          # learner built from conf/config.yaml
store: feedback.sqlite    # a SQLite file, or a SQLAlchemy URL (postgresql+psycopg://user@host/db)
host: 127.0.0.1           # a non-loopback host needs an explicit token
port: 8765                # 0 = any free port (the printed line says which)
token: null               # null = made once, printed once, kept in STORE.token (mode 0600)
checkpoint_dir: null      # the server's own checkpoints; null = STORE.checkpoints/ beside a
                          # SQLite store (required for any other URL)
checkpoint_every: 10      # checkpoint the learner every N corrections (and on shutdown)
reopen_hours: 24          # after a restart, trajectories shown this recently and not yet answered
                          # can still be corrected (the restart replays from an older checkpoint)
trusted_targets: []       # _target_ names of your own classes the checkpoint may build

hydra:
  run:
    dir: outputs/serve/${now:%Y-%m-%d_%H-%M-%S}
  output_subdir: null
  job:
    chdir: false
  job_logging:            # log lines go to stderr: stdout carries only the "serving" line
    handlers:
      console:
        stream: ext://sys.stderr
