"""tuned_collector: fewer collections inside the block, CPython's settings restored after it."""

import gc

from coactive_torch.collector import tuned_collector


def test_collector_is_tuned_inside_and_restored_after():
    before = gc.get_threshold()
    keep = [[i] for i in range(1000)]  # long-lived objects alive when the block starts
    with tuned_collector(young_threshold=12_345):
        assert gc.get_threshold()[0] == 12_345
        assert gc.get_freeze_count() >= len(keep)
        cycle: list = []
        cycle.append(cycle)  # cyclic garbage made inside the block is still collected
        del cycle
        assert gc.collect() >= 1
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0


def test_collector_is_restored_when_the_block_raises():
    before = gc.get_threshold()
    try:
        with tuned_collector():
            raise RuntimeError("boom")
    except RuntimeError:
        pass
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0
