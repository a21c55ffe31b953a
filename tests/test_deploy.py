"""The deployment files stay honest: docker-compose.yml is a well-formed deployment of real
commands and settings, and the Dockerfile runs the same Makefile targets the README uses.
(Docker does not run on our machines, so this is what CI can prove.)"""

from __future__ import annotations

import re

import yaml
from support import ROOT

from fourrc.cli import COMMANDS
from fourrc.server.settings import Settings

COMPOSE = yaml.safe_load((ROOT / "docker-compose.yml").read_text())
DOCKERFILE = (ROOT / "Dockerfile").read_text()
MAKE_TARGETS = set(re.findall(r"^([a-z][\w-]*):", (ROOT / "Makefile").read_text(), re.M))
SETTINGS = {f"FOURRC_{name.upper()}" for name in Settings.model_fields} | {"FOURRC_WORKER_GRACE_S"}


def _command(service: dict) -> list[str]:
    cmd = service.get("command", [])
    return cmd.split() if isinstance(cmd, str) else cmd


def test_compose_services_and_their_wiring():
    services = COMPOSE["services"]
    assert {"redis-latents", "redis-state", "api", "worker", "gateway"} <= set(services)
    latents = " ".join(_command(services["redis-latents"]))
    assert "--maxmemory-policy allkeys-lru" in latents and "--maxmemory " in latents
    assert '--save ""' in latents and "--appendonly no" in latents
    state = " ".join(_command(services["redis-state"]))
    assert "--maxmemory-policy noeviction" in state and "--appendonly yes" in state
    assert any(v.endswith(":/data") for v in services["redis-state"]["volumes"])  # persisted
    for name in ("api", "worker"):
        svc = services[name]
        cmd = _command(svc)
        assert cmd[0] == "fourrc" and cmd[1] in COMMANDS
        env = svc["environment"]
        assert env["FOURRC_REDIS_URL"].startswith("redis://redis-latents:")
        assert env["FOURRC_STATE_REDIS_URL"].startswith("redis://redis-state:")
        for dep in ("redis-latents", "redis-state"):
            assert svc["depends_on"][dep]["condition"] == "service_healthy"
        assert "replicas" in svc["deploy"]
        assert any(v.startswith("uploads:") for v in svc["volumes"])  # workers read what the API wrote
    assert _command(services["api"])[1] == "serve" and _command(services["worker"])[1] == "worker"
    assert "/readyz" in " ".join(services["api"]["healthcheck"]["test"])
    assert "gpu" in (ROOT / "docker-compose.yml").read_text()  # the GPU reservation, commented, for GPU hosts
    for svc in services.values():
        assert "healthcheck" in svc
    # the image's HEALTHCHECK asks port 8000: a worker opens none, so it must not inherit it
    assert services["worker"]["healthcheck"] == {"disable": True}
    assert "8000" in (ROOT / "Dockerfile").read_text().split("HEALTHCHECK", 1)[1].splitlines()[1]
    nginx = (ROOT / "deploy" / "nginx.conf").read_text()
    assert "http://api:8000" in nginx and "proxy_request_buffering off" in nginx


def test_compose_uses_only_real_settings():
    for svc in COMPOSE["services"].values():
        for key in svc.get("environment") or {}:
            if key.startswith("FOURRC_"):
                assert key in SETTINGS, f"{key} is not a setting"


def test_dockerfile_runs_the_readme_steps():
    froms = re.findall(r"^FROM ", DOCKERFILE, re.M)
    assert len(froms) >= 2, "multi-stage build"
    assert re.search(r"slim", DOCKERFILE)
    runs = " ".join(re.findall(r"^RUN (.*)", DOCKERFILE.replace("\\\n", " "), re.M))
    used = set(re.findall(r"make (\w+)", runs))
    assert {"setup", "heads"} <= used <= MAKE_TARGETS
    assert re.search(r"^USER (?!root)\w+", DOCKERFILE, re.M), "runs as a non-root user"
    assert "ARG TORCH_PIP_ARGS" in DOCKERFILE and "download.pytorch.org/whl/cpu" in DOCKERFILE
    assert re.search(r"^HEALTHCHECK .*\n?.*/healthz", DOCKERFILE, re.M)
    assert 'CMD ["fourrc", "serve"]' in DOCKERFILE
    for key in re.findall(r"(FOURRC_\w+)=", DOCKERFILE):
        assert key in SETTINGS, key
    readme = (ROOT / "README.md").read_text()
    for target in ("serve", "test"):
        assert f"make {target}" in readme and target in MAKE_TARGETS
    assert "make test" in (ROOT / ".ci" / "run").read_text()
