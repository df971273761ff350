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
    assert memo.get_or_compute("k", b, compute) == 2  # another owner: computed (and now stored for b)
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
    assert tensor_key(a) == tensor_key(a.clone()) and hash(tensor_key(a)) == hash(tensor_key(a.clone()))
    assert tensor_key(a) != tensor_key(a.double())  # same values, another dtype
    assert tensor_key(a) != tensor_key(a.reshape(2, 3))  # same bytes, another shape
    b = a.clone()
    b[0] = 0.5
    assert tensor_key(a) != tensor_key(b) and tensor_key(None) is None
