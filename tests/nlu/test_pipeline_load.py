"""Loading the shipped pipeline skips what only training needs."""

from __future__ import annotations

import subprocess
import sys

CHECK = """
import sys
import torch
from chatbot.nlu.pipeline import load_parser
parser = load_parser()
assert parser.parse("bring me a coke").sentences, "no parse"
print("torch._dynamo" in sys.modules, hasattr(
    torch.optim.Optimizer.add_param_group.__wrapped__, "__dynamo_disable"))
"""


def test_loading_the_models_does_not_import_torch_dynamo_and_leaves_torch_as_it_was() -> None:
    # a fresh interpreter: other tests may have imported torch._dynamo in this one
    done = subprocess.run(
        [sys.executable, "-c", CHECK], capture_output=True, text=True, timeout=300, check=True
    )
    assert done.stdout.split() == ["False", "False"]
