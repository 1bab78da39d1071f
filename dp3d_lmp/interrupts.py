"""Runtime control of a running case (guide 7.2, dp3D's -write_log, -write_coord,
-clean_stop): SIGINT and SIGTERM ask for a clean stop, and so does a request file that
'dp3d-lmp signal OUT clean_stop' writes into the output folder; 'write_coord' and
'write_log' ask for a _coord (with its _histc) or the result rows now, the run going on.

Between two chunks the driver asks check(): every rank takes part (one small reduction),
so that all ranks stop, or write, at the same step."""

from __future__ import annotations

import os
import signal
from pathlib import Path

REQUEST_FILE = "dp3d_request"       # in the output folder: one of REQUESTS
REQUESTS = ("write_log", "write_coord", "clean_stop")
# what a clean stop by signal returns (128 + the signal's number, the shells' convention)
SIGNAL_EXIT = {"SIGINT": 128 + signal.SIGINT, "SIGTERM": 128 + signal.SIGTERM}
CHECK_EVERY = 10                    # chunks between two looks at the request file


class RunControl:
    def __init__(self, out_dir: Path, world) -> None:
        self.request_file = out_dir / REQUEST_FILE
        self.world = world
        self.caught: str | None = None      # the signal's name, once one came
        self.calls = 0
        if world.Get_rank() == 0:           # a request left from an earlier run is void
            self.request_file.unlink(missing_ok=True)
        self.previous = {}
        for sig in (signal.SIGINT, signal.SIGTERM):
            try:
                self.previous[sig] = signal.signal(sig, self._catch)
            except ValueError:              # not the main thread: no handlers
                pass

    def _catch(self, signum, _frame) -> None:
        self.caught = signal.Signals(signum).name

    def check(self, last: bool = False) -> set[str]:
        """The requests every rank agrees on now: a subset of REQUESTS. At the run's last
        chunk (last=True) the request file is read whatever the count, so that a request
        made just before the end is honoured, not left behind."""
        self.calls += 1
        mine = 0
        if self.caught:
            mine |= 4
        if self.world.Get_rank() == 0 and (last or self.calls % CHECK_EVERY == 0):
            mine |= self._read_request_file()
        if self.world.Get_size() > 1:
            from mpi4py import MPI

            mine = self.world.allreduce(mine, op=MPI.BOR)
        return {name for bit, name in ((1, "write_log"), (2, "write_coord"), (4, "clean_stop"))
                if mine & bit}

    def _read_request_file(self) -> int:
        try:
            text = self.request_file.read_text().strip()
        except OSError:
            return 0
        self.request_file.unlink(missing_ok=True)
        return {"write_log": 1, "write_coord": 2, "clean_stop": 4 | 2 | 1}.get(text, 0)

    def restore(self) -> None:
        for sig, handler in self.previous.items():
            signal.signal(sig, handler)


def write_request(out_dir: Path, request: str) -> Path:
    """'dp3d-lmp signal OUT REQUEST': the file the running case reads between chunks."""
    if request not in REQUESTS:
        raise ValueError(f"request '{request}': expected one of {', '.join(REQUESTS)}")
    if not (out_dir / "log").is_file():
        raise FileNotFoundError(f"{out_dir} holds no run's log: give the output folder of "
                                "the running case")
    target = out_dir / REQUEST_FILE
    # written aside and renamed: the running case never reads a half-written (empty) file,
    # which it would take for no request and delete
    aside = out_dir / f".{REQUEST_FILE}.{os.getpid()}"
    aside.write_text(request + "\n")
    os.replace(aside, target)
    return target
