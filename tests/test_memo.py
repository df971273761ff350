"""OwnedMemo: hits need the same owner object, and the memo stays bounded."""

from coactive_torch.memo import OwnedMemo


def test_a_hit_needs_the_same_owner_and_none_is_a_value():
    memo = OwnedMemo(4)
    a, b = object(), object()
    memo.put("k", a, None)
    assert memo.get("k", a) == (True, None)
    assert memo.get("k", b) == (False, None)
    assert memo.get("other", a) == (False, None)


def test_get_or_compute_computes_once_per_key_and_owner():
    memo = OwnedMemo(4)
    a, b = object(), object()
    calls = []
    compute = lambda: calls.append(1) or len(calls)  # noqa: E731
    assert memo.get_or_compute("k", a, compute) == 1
    assert memo.get_or_compute("k", a, compute) == 1 and len(calls) == 1
    assert (
        memo.get_or_compute("k", b, compute) == 2
    )  # another owner: computed (and now stored for b)
    assert memo.get("k", b) == (True, 2)


def test_memo_starts_afresh_when_full():
    memo = OwnedMemo(2)
    o = object()
    memo.put(1, o, "x")
    memo.put(2, o, "y")
    assert len(memo) == 2
    memo.put(3, o, "z")
    assert len(memo) == 1 and memo.get(3, o) == (True, "z") and memo.get(1, o) == (False, None)


def test_tensor_key_is_equal_only_for_equal_dtype_shape_and_bytes():
    import torch

    from coactive_torch.memo import tensor_key

    a = torch.arange(6, dtype=torch.float32)
    assert tensor_key(a) == tensor_key(a.clone()) and hash(tensor_key(a)) == hash(
        tensor_key(a.clone())
    )
    assert tensor_key(a) != tensor_key(a.double())  # same values, another dtype
    assert tensor_key(a) != tensor_key(a.reshape(2, 3))  # same bytes, another shape
    b = a.clone()
    b[0] = 0.5
    assert tensor_key(a) != tensor_key(b) and tensor_key(None) is None


def test_the_caching_switch_turns_registered_memos_and_workspace_caches_off():
    from coactive_torch.memo import BoundedCache, caching, caching_enabled

    named, owned, bounded = (
        OwnedMemo(4, name="tests.switch_probe", key="a probe"),
        OwnedMemo(4),
        BoundedCache(4),
    )
    o = object()
    named.put("k", o, 1)
    owned.put("k", o, 1)
    bounded.put("k", 1)
    with caching(False):
        assert not caching_enabled()
        assert (
            named.get("k", o) == (False, None) and bounded.get("k") is None
        )  # off: every read misses
        assert owned.get("k", o) == (
            True,
            1,
        )  # a memo owned by one object (one run) is not switched
        named.put("j", o, 2)
        bounded.put("j", 2)
    assert caching_enabled() and named.get("k", o) == (True, 1) and bounded.get("k") == 1  # kept
    assert (
        named.get("j", o) == (False, None) and bounded.get("j") is None
    )  # nothing stored while off


def test_bounded_cache_drops_the_least_recently_used():
    from coactive_torch.memo import BoundedCache

    c = BoundedCache(2)
    c.put("a", 1)
    c.put("b", 2)
    assert c.get("a") == 1  # a is now the most recently used
    c.put("c", 3)
    assert c.get("b") is None and c.get("a") == 1 and c.get("c") == 3 and len(c) == 2
    assert c.get_or_compute("d", lambda: 4) == 4 and list(c) == ["c", "d"]
