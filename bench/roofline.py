"""The roofline of an exported head: FLOPs from its ONNX graph, time per operator family from ONNX
Runtime's profiler, and this machine's sustained ORT fp32 MatMul and Conv throughput.

Used by ``bench/heads.py``; on its own::

    .venv/bin/python bench/roofline.py EXPORT_DIR --head motion --grid 18 24 --threads 1

FLOPs (multiply-add = 2) are counted for MatMul, Gemm, Conv and ConvTranspose (and their
quantised forms MatMulInteger, ConvInteger, QLinearConv, QLinearMatMul), at the real shapes of a
run: the graph's symbolic input dims are set to the run's sizes and ONNX shape inference (with data
propagation) resolves every intermediate shape; a value it cannot resolve is read from one ORT run
that exposes it as an output, so no node is left uncounted.  Attention is exported as MatMul,
Softmax, MatMul (the two MatMuls are counted).  Everything else (LayerNorm, Add, Resize, RoPE's
Sin/Cos/Concat, Softmax, ...) is "other": it moves memory and has no FLOPs in this count.

Stages: in the exported motion graph the transformer decoder comes first and the DPT reads its
output, so nodes before the first Conv are the decoder and the rest the DPT (a graph check, not a
name convention: ``stage_of`` is tested).  The geometry graph is the DualDPT plus the camera
decoder's few small Gemms (< 0.1 % of its FLOPs), reported as "DPT"; the camera head is its own
graph.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from collections import defaultdict
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import onnx
from onnx import helper, numpy_helper, shape_inference

MATMUL_OPS = {"MatMul", "Gemm", "MatMulInteger", "QLinearMatMul", "FusedMatMul", "FusedGemm", "QGemm"}
MATMUL_OPS |= {"DynamicQuantizeMatMul", "MatMulIntegerToFloat", "QAttention", "Attention"}
CONV_OPS = {"Conv", "ConvInteger", "QLinearConv", "FusedConv", "NhwcFusedConv", "NhwcConv"}
CONVT_OPS = {"ConvTranspose"}
QUANT_OPS = {"QuantizeLinear", "DequantizeLinear", "DynamicQuantizeLinear"}
FAMILIES = ("MatMul", "Conv", "ConvTranspose", "Quantize", "other")


def family_of(op_type: str) -> str:
    """Operator family of a graph or profiler op name (ORT's fused kernels keep their family)."""
    if op_type in MATMUL_OPS:
        return "MatMul"
    if op_type in CONV_OPS:
        return "Conv"
    if op_type in CONVT_OPS:
        return "ConvTranspose"
    if op_type in QUANT_OPS:
        return "Quantize"
    return "other"


# --------------------------------------------------------------------------------------------
# FLOPs from the graph
# --------------------------------------------------------------------------------------------


def _concrete(model: onnx.ModelProto, input_shapes: Mapping[str, tuple[int, ...]]) -> onnx.ModelProto:
    """A copy whose graph inputs have the given static shapes, shapes inferred through the graph."""
    m = onnx.ModelProto()
    m.CopyFrom(model)
    if m.functions:
        from onnx import inliner

        m = inliner.inline_local_functions(m)
    for value in m.graph.input:
        if value.name not in input_shapes:
            continue
        dims = value.type.tensor_type.shape.dim
        shape = input_shapes[value.name]
        if len(dims) != len(shape):
            raise ValueError(f"{value.name}: graph rank {len(dims)}, given shape {shape}")
        for d, size in zip(dims, shape):
            d.Clear()
            d.dim_value = int(size)
    del m.graph.value_info[:]
    return shape_inference.infer_shapes(m, data_prop=True)


def _shapes(model: onnx.ModelProto) -> dict[str, tuple[int, ...] | None]:
    out: dict[str, tuple[int, ...] | None] = {}
    for init in model.graph.initializer:
        out[init.name] = tuple(int(d) for d in init.dims)
    for v in [*model.graph.input, *model.graph.value_info, *model.graph.output]:
        t = v.type.tensor_type
        if not t.HasField("shape"):
            continue
        dims = [d.dim_value if d.HasField("dim_value") else None for d in t.shape.dim]
        out[v.name] = None if any(d is None for d in dims) else tuple(int(d) for d in dims)
    return out


def _measured_shapes(
    model: onnx.ModelProto, names: list[str], feeds: Mapping[str, np.ndarray]
) -> dict[str, tuple[int, ...]]:
    """Shapes of intermediate values from one ORT run that exposes them as graph outputs."""
    import onnxruntime as ort

    m = onnx.ModelProto()
    m.CopyFrom(model)
    have = {o.name for o in m.graph.output}
    for n in names:
        if n not in have:
            m.graph.output.append(helper.make_empty_tensor_value_info(n))
    so = ort.SessionOptions()
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_DISABLE_ALL  # keep every value
    so.log_severity_level = 3
    sess = ort.InferenceSession(m.SerializeToString(), so, providers=["CPUExecutionProvider"])
    got = sess.run(names, dict(feeds))
    return {n: tuple(a.shape) for n, a in zip(names, got)}


def _prod(xs) -> int:
    p = 1
    for x in xs:
        p *= int(x)
    return p


def node_flops(node: onnx.NodeProto, shape: Mapping[str, tuple[int, ...]]) -> int:
    """FLOPs of one node (2 per multiply-add); 0 for operators without a GEMM/conv."""
    op = node.op_type
    attrs = {a.name: helper.get_attribute_value(a) for a in node.attribute}
    if op in ("MatMul", "MatMulInteger", "QLinearMatMul"):
        a_name, b_name = (node.input[0], node.input[1]) if op != "QLinearMatMul" else (node.input[0], node.input[3])
        a, b = shape[a_name], shape[b_name]
        a2 = a if len(a) > 1 else (1, *a)
        b2 = b if len(b) > 1 else (*b, 1)
        batch = np.broadcast_shapes(tuple(a2[:-2]), tuple(b2[:-2]))
        return 2 * _prod(batch) * a2[-2] * a2[-1] * b2[-1]
    if op == "Gemm":
        a, b = shape[node.input[0]], shape[node.input[1]]
        m, k = (a[1], a[0]) if attrs.get("transA", 0) else (a[0], a[1])
        n = b[0] if attrs.get("transB", 0) else b[1]
        return 2 * m * k * n
    if op in ("Conv", "ConvInteger", "QLinearConv"):
        w_name = node.input[1] if op != "QLinearConv" else node.input[3]
        out_name = node.output[0]
        w, y = shape[w_name], shape[out_name]
        # y: (N, Cout, *spatial); w: (Cout, Cin/group, *kernel)
        return 2 * _prod(y) * _prod(w[1:])
    if op == "ConvTranspose":
        x, w = shape[node.input[0]], shape[node.input[1]]
        # x: (N, Cin, *spatial); w: (Cin, Cout/group, *kernel): every input pixel scatters a kernel
        return 2 * _prod(x) * _prod(w[1:])
    return 0


def _flop_inputs(node: onnx.NodeProto) -> list[str]:
    op = node.op_type
    if op in ("MatMul", "MatMulInteger"):
        return [node.input[0], node.input[1]]
    if op == "QLinearMatMul":
        return [node.input[0], node.input[3]]
    if op == "Gemm":
        return [node.input[0], node.input[1]]
    if op in ("Conv", "ConvInteger"):
        return [node.input[1], node.output[0]]
    if op == "QLinearConv":
        return [node.input[3], node.output[0]]
    if op == "ConvTranspose":
        return [node.input[0], node.input[1]]
    return []


def stage_of(nodes: list[onnx.NodeProto], split_at_first_conv: bool) -> list[str]:
    """Per node, "decoder" (before the graph's first Conv) or "DPT" (from it on); all "DPT" when
    ``split_at_first_conv`` is false."""
    if not split_at_first_conv:
        return ["DPT"] * len(nodes)
    first = next((i for i, n in enumerate(nodes) if family_of(n.op_type) == "Conv"), len(nodes))
    return ["decoder" if i < first else "DPT" for i in range(len(nodes))]


def count_flops(
    model: onnx.ModelProto | str | os.PathLike,
    input_shapes: Mapping[str, tuple[int, ...]],
    feeds: Mapping[str, np.ndarray] | None = None,
    split_stages: bool = False,
) -> dict:
    """FLOPs of ``model`` at ``input_shapes``: ``{"total", "by_family": {...}, "by_stage": {...},
    "by_stage_family": {stage: {family: ...}}, "nodes": n counted, "measured_shapes": n}``.  ``feeds`` (arrays of those shapes) are needed only
    when shape inference leaves a counted node's shape unknown."""
    if not isinstance(model, onnx.ModelProto):
        model = onnx.load(str(model))
    m = _concrete(model, input_shapes)
    shape = _shapes(m)
    nodes = list(m.graph.node)
    unknown = sorted({n for node in nodes for n in _flop_inputs(node) if shape.get(n) is None})
    if unknown:
        if feeds is None:
            raise ValueError(f"shape inference left {len(unknown)} shapes unknown (e.g. {unknown[:3]}); pass feeds")
        shape.update(_measured_shapes(m, unknown, feeds))
    by_family: dict[str, int] = defaultdict(int)
    by_stage: dict[str, int] = defaultdict(int)
    by_stage_family: dict[str, dict[str, int]] = defaultdict(lambda: defaultdict(int))
    counted = 0
    for node, stage in zip(nodes, stage_of(nodes, split_stages)):
        f = node_flops(node, shape)
        if f:
            counted += 1
            by_family[family_of(node.op_type)] += f
            by_stage[stage] += f
            by_stage_family[stage][family_of(node.op_type)] += f
    return {
        "total": int(sum(by_family.values())),
        "by_family": dict(by_family),
        "by_stage": dict(by_stage),
        "by_stage_family": {k: dict(v) for k, v in by_stage_family.items()},
        "nodes": counted,
        "measured_shapes": len(unknown),
    }


# --------------------------------------------------------------------------------------------
# Time per operator family (ORT profiler)
# --------------------------------------------------------------------------------------------


def profile_families(
    path: str | os.PathLike,
    feeds: Mapping[str, np.ndarray],
    threads: int,
    runs: int = 5,
    split_stages: bool = False,
) -> dict:
    """Mean ms per run of each operator family, each op type and each stage, and of the kernels
    after the run's last Resize, from ORT's profiler (kernel time of each node; the session as
    the server opens it).  Stage split: kernels that run
    before the run's first Conv-family kernel are the decoder (sequential execution)."""
    import onnxruntime as ort

    from fourrc.export.runtime import session_options

    so = session_options(threads)
    so.enable_profiling = True
    with tempfile.TemporaryDirectory() as tmp:
        so.profile_file_prefix = str(Path(tmp) / "prof")
        sess = ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])
        sess.run(None, dict(feeds))  # warm-up (allocations), dropped below
        for _ in range(runs):
            sess.run(None, dict(feeds))
        events = json.loads(Path(sess.end_profiling()).read_text())
    # Node events of all runs in order; every run executes the same kernels (sequential execution).
    nodes = [e for e in events if e.get("cat") == "Node" and e.get("name", "").endswith("_kernel_time")]
    n_runs = runs + 1
    per = len(nodes) // n_runs
    kept = nodes[per:]  # drop the warm-up run
    by_op: dict[str, float] = defaultdict(float)
    by_family: dict[str, float] = defaultdict(float)
    by_stage: dict[str, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    after_last_resize = 0.0
    for r in range(runs):
        run_events = kept[r * per : (r + 1) * per]
        first = next(
            (i for i, e in enumerate(run_events) if family_of(e["args"].get("op_name", "")) == "Conv"), len(run_events)
        )
        last = max((i for i, e in enumerate(run_events) if e["args"].get("op_name") == "Resize"), default=None)
        if last is not None:
            after_last_resize += sum(e["dur"] for e in run_events[last + 1 :]) / 1e3 / runs
        for i, e in enumerate(run_events):
            op = e["args"].get("op_name", "?")
            ms = e["dur"] / 1e3 / runs
            by_op[op] += ms
            by_family[family_of(op)] += ms
            stage = "decoder" if split_stages and i < first else "DPT"
            by_stage[stage][family_of(op)] += ms
    return {
        "kernel_ms": sum(by_family.values()),
        "by_family": dict(by_family),
        "by_op": dict(sorted(by_op.items(), key=lambda kv: -kv[1])),
        "by_stage": {k: dict(v) for k, v in by_stage.items()},
        # the DPT's last stage: the convs that run at full resolution after its last upsampling
        "after_last_resize_ms": after_last_resize,
    }


# --------------------------------------------------------------------------------------------
# This machine's sustained throughput
# --------------------------------------------------------------------------------------------


def _session(model: onnx.ModelProto, threads: int):
    import onnxruntime as ort

    from fourrc.export.runtime import session_options

    return ort.InferenceSession(model.SerializeToString(), session_options(threads), providers=["CPUExecutionProvider"])


def matmul_model(m: int, k: int, n: int) -> onnx.ModelProto:
    """x (m, k) @ W (k, n), W a constant: the shape of a transformer's linear layer."""
    rng = np.random.default_rng(0)
    w = numpy_helper.from_array(rng.standard_normal((k, n)).astype(np.float32), "W")
    g = helper.make_graph(
        [helper.make_node("MatMul", ["x", "W"], ["y"])],
        "matmul",
        [helper.make_tensor_value_info("x", onnx.TensorProto.FLOAT, [m, k])],
        [helper.make_tensor_value_info("y", onnx.TensorProto.FLOAT, [m, n])],
        [w],
    )
    return helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)])


def conv_model(c_in: int, c_out: int, hh: int, ww: int, k: int = 3) -> onnx.ModelProto:
    """A same-padded k x k Conv (c_in -> c_out) on a (1, c_in, hh, ww) map: a DPT layer's shape."""
    rng = np.random.default_rng(0)
    w = numpy_helper.from_array((rng.standard_normal((c_out, c_in, k, k)) * 0.05).astype(np.float32), "W")
    b = numpy_helper.from_array(np.zeros(c_out, np.float32), "b")
    g = helper.make_graph(
        [helper.make_node("Conv", ["x", "W", "b"], ["y"], pads=[k // 2] * 4)],
        "conv",
        [helper.make_tensor_value_info("x", onnx.TensorProto.FLOAT, [1, c_in, hh, ww])],
        [helper.make_tensor_value_info("y", onnx.TensorProto.FLOAT, [1, c_out, hh, ww])],
        [w, b],
    )
    return helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)])


def sustained_gflops(model: onnx.ModelProto, threads: int, seconds: float = 1.0) -> tuple[float, float]:
    """(GFLOP/s, ms per call): median over calls for ``seconds`` after a warm-up."""
    sess = _session(model, threads)
    x = model.graph.input[0]
    shape = [d.dim_value for d in x.type.tensor_type.shape.dim]
    feed = {x.name: np.random.default_rng(1).standard_normal(shape).astype(np.float32)}
    flops = count_flops(model, {x.name: tuple(shape)})["total"]
    for _ in range(3):
        sess.run(None, feed)
    times: list[float] = []
    t_end = time.perf_counter() + seconds
    while time.perf_counter() < t_end or len(times) < 5:
        t0 = time.perf_counter()
        sess.run(None, feed)
        times.append(time.perf_counter() - t0)
    ms = statistics.median(times) * 1e3
    return flops / (ms * 1e-3) / 1e9, ms


def machine_peak(threads: int, width: int = 384, tokens: int = 432, hw: tuple[int, int] = (72, 96)) -> dict:
    """This machine's sustained ORT fp32 MatMul GFLOP/s (tokens x width @ width x 4width: an MLP's
    first layer) and Conv GFLOP/s (3x3, 64 -> 64 channels on an hw map: a DPT refinenet conv)."""
    mm, mm_ms = sustained_gflops(matmul_model(tokens, width, 4 * width), threads)
    cv, cv_ms = sustained_gflops(conv_model(64, 64, *hw), threads)
    return {
        "MatMul": mm,
        "Conv": cv,
        "peak": max(mm, cv),
        "shapes": {"MatMul": f"{tokens}x{width} @ {width}x{4 * width}", "Conv": f"3x3 64->64 on {hw[0]}x{hw[1]}"},
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("export_dir", type=Path)
    ap.add_argument("--head", default="motion", choices=("geometry", "geometry_scaled", "camera", "motion"))
    ap.add_argument("--divisor", type=int, default=2, help="geometry_scaled: the scale 1/divisor")
    ap.add_argument("--grid", type=int, nargs=2, default=(18, 24), metavar=("H", "W"), help="patch grid")
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args(argv)

    from fourrc.export import load_heads

    heads = load_heads(args.export_dir, threads=args.threads)
    sess = heads.sessions()[args.head]
    feeds = sess.example_feeds(1, *args.grid, seed=0, divisor=args.divisor)
    flops = count_flops(sess.path, {k: v.shape for k, v in feeds.items()}, feeds, split_stages=args.head == "motion")
    prof = profile_families(sess.path, feeds, args.threads, split_stages=args.head == "motion")
    peak = machine_peak(args.threads)
    print(json.dumps({"flops": flops, "profile": prof, "peak": peak}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
