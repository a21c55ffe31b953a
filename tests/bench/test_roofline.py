"""bench/roofline.py: FLOP counts from an ONNX graph, on graphs whose FLOPs are known by hand."""

from __future__ import annotations

import importlib.util

import numpy as np
import onnx
import pytest
from onnx import TensorProto, helper, numpy_helper
from support import ROOT


@pytest.fixture(scope="module")
def roofline():
    spec = importlib.util.spec_from_file_location("roofline", ROOT / "bench" / "roofline.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _init(name, shape):
    return numpy_helper.from_array(np.random.default_rng(0).standard_normal(shape).astype(np.float32), name)


def small_graph():
    """x (B, 6, 10, 12) -> Conv 3x3 (6->8, stride 1, pad 1) -> ConvTranspose 2x2 stride 2 (8->4)
    -> reshape to tokens through Shape (only data propagation knows the shape) -> MatMul (.., 4 x 5)
    -> attention-like batched MatMul with its own transpose -> Gemm on a pooled vector."""
    B, H, W = "B", "H", "W"
    nodes = [
        helper.make_node("Conv", ["x", "w1", "b1"], ["c1"], pads=[1, 1, 1, 1]),
        helper.make_node("ConvTranspose", ["c1", "w2"], ["c2"], strides=[2, 2]),  # (B, 4, 20, 24)
        helper.make_node("Shape", ["c2"], ["s"]),
        helper.make_node("Slice", ["s", "zero", "one", "zero"], ["s0"]),  # [B]
        helper.make_node("Concat", ["s0", "minus1", "four"], ["tok_shape"], axis=0),
        helper.make_node("Transpose", ["c2"], ["c2t"], perm=[0, 2, 3, 1]),
        helper.make_node("Reshape", ["c2t", "tok_shape"], ["tok"]),  # (B, 480, 4)
        helper.make_node("MatMul", ["tok", "w3"], ["m1"]),  # (B, 480, 5)
        helper.make_node("Transpose", ["m1"], ["m1t"], perm=[0, 2, 1]),  # (B, 5, 480)
        helper.make_node("MatMul", ["m1", "m1t"], ["att"]),  # (B, 480, 480)
        helper.make_node("ReduceMean", ["m1", "one"], ["pooled"], keepdims=0),  # (B, 5)
        helper.make_node("Gemm", ["pooled", "w4"], ["y"], transB=1),  # (B, 7)
    ]
    inits = [
        _init("w1", (8, 6, 3, 3)),
        _init("b1", (8,)),
        _init("w2", (8, 4, 2, 2)),
        _init("w3", (4, 5)),
        _init("w4", (7, 5)),
        numpy_helper.from_array(np.array([0], np.int64), "zero"),
        numpy_helper.from_array(np.array([1], np.int64), "one"),
        numpy_helper.from_array(np.array([-1], np.int64), "minus1"),
        numpy_helper.from_array(np.array([4], np.int64), "four"),
    ]
    g = helper.make_graph(
        nodes,
        "small",
        [helper.make_tensor_value_info("x", TensorProto.FLOAT, [B, 6, H, W])],
        [
            helper.make_tensor_value_info("y", TensorProto.FLOAT, ["B", 7]),
            helper.make_tensor_value_info("att", TensorProto.FLOAT, ["B", "T", "T"]),
        ],
        inits,
    )
    return helper.make_model(g, opset_imports=[helper.make_opsetid("", 18)])


def known_flops(b, h, w):
    conv = 2 * b * 8 * h * w * 6 * 9
    convt = 2 * b * 8 * h * w * 4 * 4  # every input pixel scatters a 4-channel 2x2 kernel
    tokens = (2 * h) * (2 * w)
    mm = 2 * b * tokens * 4 * 5
    att = 2 * b * tokens * 5 * tokens
    gemm = 2 * b * 5 * 7
    return {"Conv": conv, "ConvTranspose": convt, "MatMul": mm + att + gemm}


@pytest.mark.parametrize("b,h,w", [(1, 10, 12), (3, 7, 5)])
def test_flops_of_a_graph_with_known_flops(roofline, b, h, w):
    model = small_graph()
    onnx.checker.check_model(model)
    feeds = {"x": np.zeros((b, 6, h, w), np.float32)}
    got = roofline.count_flops(model, {"x": (b, 6, h, w)}, feeds)
    want = known_flops(b, h, w)
    assert got["by_family"] == want
    assert got["total"] == sum(want.values())
    assert got["nodes"] == 5


def test_unresolved_shapes_are_measured(roofline):
    """A Reshape whose target comes from a runtime-only value: inference cannot know it, the
    count asks one ORT run (and refuses without feeds rather than guessing)."""
    model = small_graph()
    # the target shape goes through a graph input: no propagation can resolve it
    model.graph.input.append(helper.make_tensor_value_info("n_tok", TensorProto.INT64, [1]))
    for node in model.graph.node:
        if node.op_type == "Concat":
            node.input[1] = "n_tok"
    with pytest.raises(ValueError, match="pass feeds"):
        roofline.count_flops(model, {"x": (1, 6, 10, 12), "n_tok": (1,)})
    feeds = {"x": np.zeros((1, 6, 10, 12), np.float32), "n_tok": np.array([-1], np.int64)}
    got = roofline.count_flops(model, {"x": (1, 6, 10, 12), "n_tok": (1,)}, feeds)
    assert got["by_family"] == known_flops(1, 10, 12)
    assert got["measured_shapes"] > 0


def test_stages_split_at_the_first_conv(roofline):
    nodes = [helper.make_node(op, [], []) for op in ("MatMul", "Add", "MatMul", "Conv", "MatMul", "Resize")]
    assert roofline.stage_of(nodes, True) == ["decoder", "decoder", "decoder", "DPT", "DPT", "DPT"]
    assert roofline.stage_of(nodes, False) == ["DPT"] * 6


def test_machine_peak_measures_both_kernels(roofline):
    peak = roofline.machine_peak(threads=1, width=64, tokens=64, hw=(16, 16))
    assert peak["MatMul"] > 0.1 and peak["Conv"] > 0.1  # GFLOP/s, any CPU
    assert peak["peak"] == max(peak["MatMul"], peak["Conv"])
