"""Model tests: tiny presets on 2 CPU threads (the CI machine has 2 cores)."""

import torch

torch.set_num_threads(2)
