# TensorBoard event files in the run directory's tb/ (the run passes log_dir).
_target_: coactive_torch.learning.logger.TensorBoardLogger
