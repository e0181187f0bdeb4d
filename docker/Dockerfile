# The VSS ride planner: service, worker and test image.
#   podman build -f docker/Dockerfile -t vss-planner .            (or docker build)
#   podman build --build-arg BASE_IMAGE=localhost/debian-base:bookworm ...   (no registry)
ARG BASE_IMAGE=debian:bookworm-slim
FROM ${BASE_IMAGE}

ENV DEBIAN_FRONTEND=noninteractive PIP_DISABLE_PIP_VERSION_CHECK=1 PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1
# CA certificates the build host trusts (docker/ca/*.crt, optional) so HTTPS to the package
# registries works behind an intercepting proxy.
COPY docker/ca/ /usr/local/share/ca-certificates/
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends python3 python3-venv python3-pip ca-certificates nodejs npm \
 && update-ca-certificates \
 && rm -rf /var/lib/apt/lists/*
ENV PIP_CERT=/etc/ssl/certs/ca-certificates.crt NODE_EXTRA_CA_CERTS=/etc/ssl/certs/ca-certificates.crt

WORKDIR /app
COPY pyproject.toml README.md ./
COPY planner ./planner
COPY api ./api
RUN python3 -m venv /opt/venv && /opt/venv/bin/pip install --quiet ".[service,test]"
COPY rides ./rides
COPY tests ./tests
COPY benchmarks ./benchmarks
COPY docs ./docs
# (the project's bytecode made here: the editable install does not, and PYTHONDONTWRITEBYTECODE
# would have every process compile planner/ and api/ again)
RUN /opt/venv/bin/pip install --quiet --no-deps -e . && /opt/venv/bin/python -m compileall -q planner api >/dev/null \
 && (cd tests/node && npm ci --no-audit --no-fund --silent && touch node_modules/.vss-npm-ci-done)
ENV PATH=/opt/venv/bin:$PATH VSS_DATA_DIR=/data
VOLUME /data
EXPOSE 8000
CMD ["vss", "serve", "--host", "0.0.0.0", "--port", "8000"]
