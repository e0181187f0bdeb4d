"""`vss serve | worker | keys`: the service's commands of the `vss` CLI. They reach it through the
entry-point group `vss.commands` (pyproject.toml), so the planner never imports the service;
the web stack is imported inside the commands."""

from __future__ import annotations

import functools
import sys


def _needs_service(cmd):
    """A command that needs the service's packages: without them, exit 2 with what to install."""

    @functools.wraps(cmd)
    def run(args) -> int:
        try:
            import fastapi  # noqa: F401
            import sqlalchemy  # noqa: F401
            import uvicorn  # noqa: F401
        except ImportError as exc:
            from planner.base.errors import InputError

            raise InputError(f"`vss {args.command}` needs the service's packages ({exc}): pip install 'vss-planner[service]'",
                             location="command") from None
        return cmd(args)

    return run


@_needs_service
def cmd_serve(args) -> int:
    import uvicorn

    from .app import create_app
    from .settings import Settings

    over = {}
    if args.data_dir:
        over["data_dir"] = args.data_dir
    if args.workers is not None:
        over["workers"] = args.workers
    settings = Settings(**over)
    print(f"vss: serving on http://{args.host}:{args.port} (database {settings.db_url.split('://')[0]}, data {settings.data_dir})", flush=True)
    # h11 bounds what it buffers of a request head (httptools does not): the header limit holds
    # before a byte reaches the application; proxies' X-Forwarded-* only from VSS_FORWARDED_ALLOW_IPS
    uvicorn.run(create_app(settings), host=args.host, port=args.port, log_level=args.log_level, http="h11",
                h11_max_incomplete_event_size=2 * settings.max_header_bytes,
                proxy_headers=settings.forwarded_allow_ips is not None, forwarded_allow_ips=settings.forwarded_allow_ips or "",
                timeout_keep_alive=5)
    return 0


@_needs_service
def cmd_worker(args) -> int:
    import signal
    import time

    from .db import migrate
    from .jobs import JobLimits, JobRunner
    from .settings import Settings

    settings = Settings(**({"workers": args.workers} if args.workers else {}))
    migrate(settings.db_url)
    if settings.job_backend == "procrastinate":
        import asyncio

        from .queue_pg import apply_schema, run_worker

        apply_schema(settings)
        print(f"vss: procrastinate worker on {settings.db_url.split('@')[-1]}", flush=True)
        asyncio.run(run_worker(settings, concurrency=1))
        return 0
    settings.artifact_dir.mkdir(parents=True, exist_ok=True)
    runner = JobRunner(settings.db_url, settings.artifact_dir, workers=max(1, settings.workers), lease_s=settings.job_lease_s,
                       max_attempts=settings.job_max_attempts, limits=JobLimits.from_settings(settings))
    stop = []
    signal.signal(signal.SIGTERM, lambda *a: stop.append(1))
    runner.start()
    print(f"vss: worker {runner.owner} with {runner.workers} processes on {settings.db_url.split('://')[0]}", flush=True)
    try:
        while not stop:
            time.sleep(0.5)
    except KeyboardInterrupt:
        pass
    runner.stop()
    return 0


@_needs_service
def cmd_keys(args) -> int:
    from .db import make_engine, migrate, sessions
    from .security import create_key
    from .settings import Settings

    settings = Settings()
    migrate(settings.db_url)
    with sessions(make_engine(settings.db_url))() as s:
        key = create_key(s, args.tenant)
    sys.stdout.write(key + "\n")
    return 0


def register(sub) -> None:
    p = sub.add_parser("serve", help="run the HTTP service (SQLite in VSS_DATA_DIR unless VSS_DATABASE_URL says otherwise)")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--workers", type=int, default=None, help="local compile worker processes (default VSS_WORKERS or 1)")
    p.add_argument("--data-dir", default=None, help="artifact store and embedded database (default VSS_DATA_DIR or ./data)")
    p.add_argument("--log-level", default="info")
    p.set_defaults(func=cmd_serve)

    p = sub.add_parser("worker", help="run compile jobs from the shared database (for more hosts)")
    p.add_argument("--workers", type=int, default=None)
    p.set_defaults(func=cmd_worker)

    p = sub.add_parser("keys", help="API keys")
    ks = p.add_subparsers(dest="keys_command", required=True)
    c = ks.add_parser("create", help="create a key for a tenant (printed once)")
    c.add_argument("--tenant", required=True)
    c.set_defaults(func=cmd_keys)
