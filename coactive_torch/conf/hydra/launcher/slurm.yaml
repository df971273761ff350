# SLURM via hydra-submitit-launcher: `python -m coactive_torch.experiments study --launcher slurm`
# (or `python -m coactive_torch.train --multirun hydra/launcher=slurm ...`). Edit partition /
# account for your cluster; each run needs one CPU and about 2 GB.
defaults:
  - submitit_slurm

timeout_min: 60
cpus_per_task: 1
mem_gb: 4
nodes: 1
tasks_per_node: 1
partition: null
array_parallelism: 64
setup:
  - export OMP_NUM_THREADS=1
