# @package _global_
# Learn again from a feedback store: the stored corrections, replayed in order, are the user.
#   python -m coactive_torch.train +exp=replay replay.store=lab.sqlite
# The learner must be the one the store began with: this config's (fresh), or the checkpoint
# the server started from (replay.checkpoint=PATH). The run then evaluates on the test split.
name: replay
replay:
  store: ???              # a SQLite file or a SQLAlchemy URL
  checkpoint: null        # the checkpoint the server started from; null = a fresh learner
