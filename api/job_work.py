"""The work of each kind of job, in a worker process (`api.jobs.run_job` stores what it
gives): the artifact (bytes, or a function writing them to a file) and the report."""

from __future__ import annotations

import time
from typing import Callable


def _compile(ride_doc: dict, rig_doc: dict, progress, budget=None, cache=None) -> tuple[Callable, dict]:
    """A compile job's work: a function writing the verified MCAP to a file (the store's
    staged file: the track file is never held whole in memory) and the report (with seconds
    per stage and what the cache served; the function adds the export's seconds)."""
    from planner.export import write_bundle
    from planner.model.ride import RideFile
    from planner.pipeline import compile_ride
    from planner.rigs import load_rig

    ride = RideFile.model_validate(ride_doc)
    before = cache.stats() if cache is not None else None
    compiled = compile_ride(ride, rig=load_rig(rig_doc), progress=progress, budget=budget, cache=cache)
    timings = {k: round(v, 4) for k, v in compiled.timings_s.items() if k != "compile_total"}
    report = {"duration_s": compiled.duration, "samples": compiled.track.n_samples, "segments": compiled.summary()["segments"],
              "verification": compiled.verification, "timings_s": timings}

    def write(f) -> None:
        progress("export", 0.0)
        t0 = time.perf_counter()
        write_bundle(compiled.bundle, f, cache=cache)
        report["written_at"] = time.perf_counter()
        timings["export"] = round(report["written_at"] - t0, 4)
        if cache is not None:
            after = cache.stats()
            report["cache"] = {"hits": after["hits"] - before["hits"], "misses": after["misses"] - before["misses"]}

    return write, report


def read_telemetry(params: dict):
    """The `planner.cueing.Telemetry` of a cue request (`api.models.CueRequest` as a dict); an
    InputError naming the line or message and the column if it cannot be read."""
    import base64
    import binascii

    from planner.base.errors import InputError
    from planner.cueing.telemetry import telemetry_from_csv_text
    from planner.cueing.telemetry_mcap import telemetry_from_mcap_bytes

    if params["format"] == "csv":
        if params.get("topic"):
            raise InputError("topic names a topic of an MCAP; this telemetry is CSV", location="topic")
        return telemetry_from_csv_text(params["telemetry"], source="telemetry")
    try:
        data = base64.b64decode(params["telemetry"], validate=True)
    except (binascii.Error, ValueError):
        raise InputError("format mcap: telemetry must be the MCAP file in base64", location="telemetry") from None
    return telemetry_from_mcap_bytes(data, topic=params.get("topic"), source="telemetry")


def _cue(params: dict, rig_doc: dict, progress, budget=None) -> tuple[Callable, dict]:
    """A cue job's work: a function writing the verified MCAP of the cued ride to a file (as a
    compile's, streamed), and the report (the compile's, the scorecard, the ride document to
    store)."""
    from planner.cueing import CueOptions, cue_ride
    from planner.export import write_bundle
    from planner.rigs import load_rig

    tel = read_telemetry(params)
    opts = CueOptions(method=params["method"], output_rate_hz=params["output_rate_hz"], rig=rig_doc.get("name", "williams2007"))
    res = cue_ride(tel, name=params["name"], options=opts, progress=progress, rig=load_rig(rig_doc))
    compiled = res.compiled

    def write(f) -> None:
        progress("export", 0.0)
        write_bundle(compiled.bundle, f)

    ride = res.ride.model_dump(mode="json") | {"rig": params["rig"]}
    return write, {"duration_s": compiled.duration, "samples": compiled.track.n_samples, "segments": compiled.summary()["segments"],
                  "verification": compiled.verification, "scorecard": res.scorecard, "ride": ride}


def _workspace(params: dict, rig_doc: dict, progress) -> tuple[bytes, dict]:
    """A workspace job's work: the plot and the map's summary."""
    from planner.rigs.loading import load_rig
    from planner.tools.workspace import WorkspaceSpec, workspace_png

    ws = WorkspaceSpec.model_validate(params).compute(load_rig(rig_doc), progress=progress)
    progress("plot", 0.0)
    return workspace_png(ws), {**ws.summary(), "feasible_mask": _packed_mask(ws.feasible)}


def _packed_mask(feasible) -> dict:
    """The map's feasible cells for the authoring tool's 3-D view: numpy.packbits (MSB first) of
    the (nx, ny, nz) boolean grid in C order, base64 (125 000 cells → 21 kB)."""
    import base64

    import numpy as np

    return {"encoding": "base64 packbits, C order (x, y, z), MSB first", "shape": list(feasible.shape),
            "data": base64.b64encode(np.packbits(np.asarray(feasible, dtype=bool).ravel())).decode("ascii")}
