"""The head runtime: ONNX Runtime sessions of the geometry, camera and motion heads, with
micro-batching of concurrent requests and a bounded queue."""
