# fourrc deployment: a gateway, N API replicas, M encode workers, and two Redis instances.
#   docker compose up -d --build
#   docker compose up -d --scale api=3 --scale worker=2
# The API answers on http://localhost:8000 (through the gateway).
name: fourrc

x-fourrc-env: &fourrc-env
  FOURRC_REDIS_URL: redis://redis-latents:6379/0
  FOURRC_STATE_REDIS_URL: redis://redis-state:6379/0
  FOURRC_UPLOAD_DIR: /data/uploads
  FOURRC_VIDEO_TTL_S: "86400"

services:
  # Latents: a cache. Evicts least-recently-used whole videos (one hash per video), keeps nothing on disk.
  redis-latents:
    image: redis:7.2-alpine
    command: >
      redis-server --maxmemory 4gb --maxmemory-policy allkeys-lru --save "" --appendonly no
      --lazyfree-lazy-eviction yes --lazyfree-lazy-expire yes --lazyfree-lazy-server-del yes
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped

  # Job state, the job stream, rate limits: must never evict, persisted.
  redis-state:
    image: redis:7.2-alpine
    command: redis-server --maxmemory-policy noeviction --appendonly yes --appendfsync everysec
    volumes:
      - state-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped

  api:
    build: .
    image: fourrc:latest
    command: ["fourrc", "serve", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      <<: *fourrc-env
    volumes:
      - uploads:/data/uploads
    depends_on:
      redis-latents:
        condition: service_healthy
      redis-state:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request,sys; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=2).status != 200)"]
      interval: 10s
      timeout: 3s
      start_period: 60s
      retries: 5
    deploy:
      replicas: 2
    restart: unless-stopped

  worker:
    image: fourrc:latest
    command: ["fourrc", "worker"]
    environment:
      <<: *fourrc-env
    volumes:
      - uploads:/data/uploads
    stop_grace_period: 60s   # a running encode gets FOURRC_WORKER_GRACE_S (30 s) to finish, then is handed back
    healthcheck:
      disable: true   # the image's check asks port 8000, which a worker does not open
    depends_on:
      api:
        condition: service_healthy   # also: the image is built by the api service
      redis-latents:
        condition: service_healthy
      redis-state:
        condition: service_healthy
    deploy:
      replicas: 1
      # On a GPU host, give each worker a GPU (and build the image with the CUDA torch):
      # resources:
      #   reservations:
      #     devices:
      #       - driver: nvidia
      #         count: 1
      #         capabilities: [gpu]
    restart: unless-stopped

  gateway:
    image: nginx:1.27-alpine
    volumes:
      - ./deploy/nginx.conf:/etc/nginx/nginx.conf:ro
    ports:
      # This host only: the file configures no API keys, so the API is open to whoever reaches
      # it.  Set FOURRC_API_KEYS_FILE (docs/user-guide.md, "API keys and tenants") before publishing it wider.
      - "127.0.0.1:8000:8000"
    depends_on:
      api:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "wget", "-q", "-O", "/dev/null", "http://127.0.0.1:8000/healthz"]
      interval: 10s
      timeout: 3s
      retries: 5
    restart: unless-stopped

volumes:
  uploads:
  state-data:
