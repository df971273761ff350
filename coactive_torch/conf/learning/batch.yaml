# Co-active updates aggregated over batches of feedback (the paper's batch mode).
defaults:
  - online
  - _self_
mode: batch
batch_size: 10
