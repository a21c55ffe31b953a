# syntax=docker/dockerfile:1
# fourrc server image: the same `make setup` / `make heads` steps as a checkout (docs/user-guide.md).
#   docker build -t fourrc .                                   # CPU torch (default)
#   docker build -t fourrc:cuda --build-arg TORCH_PIP_ARGS= .  # PyPI's CUDA build of torch
ARG PYTHON_IMAGE=python:3.11-slim-bookworm

FROM ${PYTHON_IMAGE} AS build
ARG TORCH_SPEC=torch==2.13.0
ARG TORCH_PIP_ARGS="--index-url https://download.pytorch.org/whl/cpu --extra-index-url https://pypi.org/simple"
RUN apt-get update && apt-get install -y --no-install-recommends make && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY . /app
# The venv lives where the runtime stage expects it; the editable install points at /app.
RUN make setup VENV=/opt/venv EXTRAS=server TORCH_SPEC="${TORCH_SPEC}" TORCH_PIP_ARGS="${TORCH_PIP_ARGS}" \
 && make heads VENV=/opt/venv ONNX_CACHE_DIR=/opt/fourrc/onnx \
 && find /opt/venv -name "__pycache__" -prune -exec rm -rf {} +

FROM ${PYTHON_IMAGE} AS runtime
RUN groupadd --system fourrc && useradd --system --gid fourrc --home-dir /home/fourrc --create-home fourrc \
 && mkdir -p /data/uploads && chown -R fourrc:fourrc /data
COPY --from=build /opt/venv /opt/venv
COPY --from=build --chown=fourrc:fourrc /opt/fourrc /opt/fourrc
COPY --from=build /app /app
ENV PATH=/opt/venv/bin:$PATH \
    PYTHONUNBUFFERED=1 \
    FOURRC_HOST=0.0.0.0 \
    FOURRC_PORT=8000 \
    FOURRC_ONNX_CACHE_DIR=/opt/fourrc/onnx \
    FOURRC_UPLOAD_DIR=/data/uploads
WORKDIR /app
USER fourrc
EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=3s --start-period=60s --retries=3 \
  CMD python -c "import urllib.request,sys; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=2).status != 200)"
CMD ["fourrc", "serve"]
