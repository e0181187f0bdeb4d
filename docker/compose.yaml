# docker compose -f docker/compose.yaml up           api + worker + postgres
# docker compose -f docker/compose.yaml run --rm tests
services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: vss
      POSTGRES_PASSWORD: vss
      POSTGRES_DB: vss
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U vss"]
      interval: 2s
      retries: 30
    volumes: [pgdata:/var/lib/postgresql/data]

  api:
    build: {context: .., dockerfile: docker/Dockerfile}
    environment:
      VSS_DATABASE_URL: postgresql://vss:vss@postgres:5432/vss
      VSS_DATA_DIR: /data
      VSS_JOB_BACKEND: procrastinate   # compiles run in the worker service
      VSS_WORKERS: "0"
      VSS_BOOTSTRAP_API_KEY: ${VSS_BOOTSTRAP_API_KEY:-}
    ports: ["8000:8000"]
    volumes: [artifacts:/data]
    depends_on: {postgres: {condition: service_healthy}}

  worker:
    build: {context: .., dockerfile: docker/Dockerfile}
    command: ["vss", "worker"]
    deploy: {replicas: 2}
    environment:
      VSS_JOB_BACKEND: procrastinate
      VSS_DATABASE_URL: postgresql://vss:vss@postgres:5432/vss
      VSS_DATA_DIR: /data
    volumes: [artifacts:/data]
    depends_on: {postgres: {condition: service_healthy}}

  tests:
    build: {context: .., dockerfile: docker/Dockerfile}
    profiles: ["tests"]
    command: ["python", "-m", "pytest", "-q", "-n", "2"]
    environment:
      VSS_TEST_POSTGRES_URL: postgresql://vss:vss@postgres:5432/vss
    depends_on: {postgres: {condition: service_healthy}}

volumes:
  pgdata: {}
  artifacts: {}
