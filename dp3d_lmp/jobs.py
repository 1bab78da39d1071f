"""'dp3d-lmp jobs': the cases running and those that ran lately, as dp3D's mydp3D and
lastdp3D tell (guide 7.2). Each run appends a line when it starts and one when it ends to
a small journal (one JSON object a line); a job whose end is missing is running while its
process lives. The journal is ~/.local/state/dp3d-lmp/jobs.jsonl, or the file that
DP3D_LMP_JOBS_FILE names. A journal that cannot be written never stops a run."""

from __future__ import annotations

import json
import os
import socket
import time
from pathlib import Path

JOBS_ENV = "DP3D_LMP_JOBS_FILE"


def jobs_file() -> Path:
    named = os.environ.get(JOBS_ENV)
    return Path(named) if named else Path.home() / ".local" / "state" / "dp3d-lmp" / "jobs.jsonl"


def _append(record: dict) -> None:
    try:
        path = jobs_file()
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("a") as fh:
            fh.write(json.dumps(record) + "\n")
    except OSError:
        pass        # the journal is a convenience: the run goes on without it


def record_start(case: Path, out: Path, ranks: int) -> None:
    _append({"event": "start", "pid": os.getpid(), "host": socket.gethostname(),
             "case": str(Path(case).resolve()), "out": str(out), "ranks": ranks,
             "time": time.time()})


def record_end(status: str) -> None:
    _append({"event": "end", "pid": os.getpid(), "host": socket.gethostname(),
             "status": status, "time": time.time()})


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def job_lines(hours: float = 24.0) -> list[str]:
    """The running jobs, then those that ended in the last `hours`, one line each."""
    try:
        lines = jobs_file().read_text().splitlines()
    except OSError:
        return ["no dp3d-lmp run recorded yet"]
    jobs: list[dict] = []
    open_jobs: dict[tuple[str, int], dict] = {}
    for ln in lines:
        try:
            r = json.loads(ln)
        except json.JSONDecodeError:
            continue
        key = (r.get("host", ""), r.get("pid", -1))
        if r.get("event") == "start":
            job = dict(r)
            open_jobs[key] = job
            jobs.append(job)
        elif r.get("event") == "end" and key in open_jobs:
            open_jobs.pop(key).update(end=r["time"], status=r.get("status", "ended"))
    here = socket.gethostname()
    now = time.time()
    running, recent = [], []
    for j in jobs:
        when = time.strftime("%Y-%m-%d %H:%M", time.localtime(j["time"]))
        where = f"{j['case']} -> {j['out']} ({j['ranks']} rank{'s' if j['ranks'] > 1 else ''})"
        if "end" not in j:
            if j["host"] != here or _alive(j["pid"]):
                running.append(f"running since {when}: {where}, pid {j['pid']} on {j['host']}")
            elif now - j["time"] < hours * 3600:
                recent.append(f"started {when}, ended without a word (killed?): {where}")
        elif now - j["end"] < hours * 3600:
            took = j["end"] - j["time"]
            recent.append(f"started {when}, {j['status']} after {took:.0f} s: {where}")
    return ([*running, *recent] if running or recent
            else [f"no dp3d-lmp run running or ended in the last {hours:g} h"])
