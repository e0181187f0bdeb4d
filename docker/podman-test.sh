#!/usr/bin/env bash
# Build the image with podman on a locally bootstrapped Debian base (no image registry is
# reachable here) and run the test suite inside the container. Used by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
export DEBIAN_FRONTEND=noninteractive
if ! command -v podman >/dev/null || ! command -v debootstrap >/dev/null; then
  apt-get update -qq
  apt-get install -y -qq podman runc debootstrap >/dev/null
fi
# crun fails on this host's hybrid cgroups; the default ulimits exceed the host's hard limits
mkdir -p /etc/containers
cat > /etc/containers/containers.conf <<'CONF'
[containers]
default_ulimits = ["nofile=20000:20000", "nproc=32768:32768"]
[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"
CONF
BASE=localhost/debian-base:bookworm
if ! podman image exists "$BASE"; then
  mirror=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
  [ -n "$mirror" ] || mirror=$(awk '/^deb / {print $2; exit}' /etc/apt/sources.list)
  root=$(mktemp -d)
  debootstrap --variant=minbase bookworm "$root" "$mirror" >/dev/null
  tar -C "$root" -c . | podman import - "$BASE" >/dev/null
  rm -rf "$root"
fi
# the CA certificates the host trusts go into the build (HTTPS to the package registries)
rm -f docker/ca/*.crt
cp /usr/local/share/ca-certificates/*.crt docker/ca/ 2>/dev/null || true
podman build -q --build-arg BASE_IMAGE="$BASE" -f docker/Dockerfile -t localhost/vss-planner:ci . >/dev/null
rm -f docker/ca/*.crt
env_args=()
[ -n "${VSS_TEST_POSTGRES_URL:-}" ] && env_args+=(-e "VSS_TEST_POSTGRES_URL=$VSS_TEST_POSTGRES_URL")
podman run --rm --network host "${env_args[@]}" localhost/vss-planner:ci python -m pytest -q -n 2 -p no:cacheprovider "$@"
