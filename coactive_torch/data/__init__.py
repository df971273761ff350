"""The instruction dataset: tasks, gold labels, loading and validation."""

from coactive_torch.data.dataset import Dataset, check_dataset, load_dataset
from coactive_torch.data.instructions import GoldStep, LabeledInstruction, Task

__all__ = ["Dataset", "GoldStep", "LabeledInstruction", "Task", "check_dataset", "load_dataset"]
