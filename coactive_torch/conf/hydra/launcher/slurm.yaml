# SLURM via hydra-submitit-launcher: `python -m coactive_torch.experiments study --launcher slurm`
# (or `python -m coactive_torch.train --multirun hydra/launcher=slurm ...`). Set partition and
# account (and qos if your cluster uses one) for your cluster, here or on the command line
# (`hydra.launcher.partition=cpu hydra.launcher.account=mylab`); each run needs one CPU and
# about 2 GB.
defaults:
  - submitit_slurm

partition: null           # your cluster's partition (null: the cluster's default)
account: null             # the account runs are charged to (null: your default)
qos: null                 # quality of service (null: none)
timeout_min: 60
cpus_per_task: 1
mem_gb: 4
nodes: 1
tasks_per_node: 1
array_parallelism: 64
setup:
  - export OMP_NUM_THREADS=1
