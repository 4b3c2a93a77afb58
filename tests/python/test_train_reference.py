"""bench/train_reference.py, the Python side of `cganrrt train --benchmark`, builds the generator
the C++ trainer exports: the same parameter shapes (the same multiset: the two list them in
different orders) as the bundled gen.pt files of both heads. Skipped where the Python has no torch."""
import importlib.util
import os

import pytest

torch = pytest.importorskip("torch")

SOURCE = os.environ["CGANRRT_SOURCE_DIR"]


def reference():
    spec = importlib.util.spec_from_file_location(
        "train_reference", os.path.join(SOURCE, "bench", "train_reference.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("model,out_channels", [("default", 1), ("paper_cpu", 3)])
def test_reference_generator_has_the_exported_parameter_shapes(model, out_channels):
    exported = torch.jit.load(os.path.join(SOURCE, "models", model, "gen.pt"))
    ours = reference().UNet(16, 8, 3, out_channels)
    def shapes(module):
        return sorted(tuple(p.shape) for p in module.parameters())

    assert shapes(exported) == shapes(ours)
