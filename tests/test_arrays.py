"""The one array wire format: little-endian, C order, whatever the producer's layout."""

from __future__ import annotations

import msgpack
import numpy as np

from fourrc import arrays


def test_the_bytes_are_little_endian_in_c_order():
    a = np.array([[1, 2], [3, 4]], dtype=">u2").T  # big-endian and Fortran-ordered
    blob = arrays.pack(a)
    assert blob == msgpack.packb({"dtype": "<u2", "shape": [2, 2], "data": bytes([1, 0, 3, 0, 2, 0, 4, 0])})
    back = arrays.unpack(blob)
    assert back.dtype == np.dtype("<u2") and np.array_equal(back, a)


def test_a_tree_round_trips_and_only_exact_maps_are_arrays():
    tree = {
        "depth": np.arange(6, dtype=np.float32).reshape(2, 3),
        "none": np.zeros((0, 3), np.float32),
        "scalar": np.float32(1.5),
        "list": [np.int64(3), (1, 2)],
        "lookalike": {"dtype": "<f4", "shape": [1], "data": b"\0\0\0\0", "extra": 1},
    }
    back = arrays.decode_tree(msgpack.unpackb(msgpack.packb(arrays.encode_tree(tree)), raw=False))
    assert np.array_equal(back["depth"], tree["depth"]) and back["none"].shape == (0, 3)
    assert back["scalar"] == 1.5 and back["list"] == [3, [1, 2]]
    assert back["lookalike"]["extra"] == 1 and isinstance(back["lookalike"]["data"], bytes)
