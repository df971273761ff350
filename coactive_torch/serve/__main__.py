"""``python -m coactive_torch.serve``: see :mod:`coactive_torch.serve.app`."""

from coactive_torch.serve.app import main

main()
