"""Runtime control (guide 7.2): SIGINT or SIGTERM stops a run cleanly on every rank (a
final _coord with its _histc, the rows, a log line saying why, exit 128 + the signal, no
traceback), and the stopped run restarts from its files; 'dp3d-lmp signal OUT
write_coord' makes a running case write a _coord and its _histc and go on."""

import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import read_rows

from dp3d_lmp.translators.coordfile import read_coord

BIN = Path(sys.executable).parent


def _start(cmd: list[str]) -> subprocess.Popen:
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def _wait_for_rows(out: Path, rows: int, proc: subprocess.Popen, timeout: float = 120.0):
    """Until the run's tstress has this many rows (the loop is running)."""
    t0 = time.time()
    while time.time() - t0 < timeout:
        t = out / "tstress"
        if t.exists() and len(t.read_text().splitlines()) > rows:
            return
        assert proc.poll() is None, proc.communicate()[0]
        time.sleep(0.05)
    raise AssertionError("the run wrote no rows")


@pytest.mark.scene
@pytest.mark.parametrize("ranks, sig", [(1, signal.SIGINT), (1, signal.SIGTERM),
                                        (2, signal.SIGINT)])
def test_a_signal_stops_the_run_cleanly_and_it_restarts(example_copy, tmp_path, ranks, sig):
    mpirun = BIN / "mpirun"
    if ranks > 1 and not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    case, out = example_copy, tmp_path / "o"
    cmd = [str(BIN / "dp3d-lmp"), str(case), "--out", str(out)]
    proc = _start([str(mpirun), "-np", str(ranks), *cmd] if ranks > 1 else cmd)
    _wait_for_rows(out, 2, proc)
    proc.send_signal(sig)                      # mpiexec passes it on to every rank
    text = proc.communicate(timeout=120)[0]
    assert proc.returncode == 128 + sig, text
    assert "Traceback" not in text and text.count(f"stopped by {sig.name}") == 1, text
    log = (out / "log").read_text()
    assert re.search(rf"simulation stopped by {sig.name} at step \d+", log), log[-500:]
    coords = sorted(p for p in out.glob("_coord*") if p.name[6:].isdigit())
    last = coords[-1]
    histc = out / f"_{last.name[6:]}_histc"
    assert histc.exists() and f"wrote {histc.name}" in log
    step = int(re.search(r"stopped by \w+ at step (\d+)", log).group(1))
    assert f"wrote {last.name} at step {step}" in log
    assert int(read_rows(out / "tstress")[-1]["timestep"]) == step
    # the restart: the last _coord and its _histc as a new case's coordinate file
    again = tmp_path / "again"
    again.mkdir()
    shutil.copy(last, again / "restart")
    shutil.copy(histc, again / "restart_histc")
    text = (case / "input_dp3D").read_text().replace("\ngas200\n", "\nrestart\n")
    (again / "input_dp3D").write_text(text.replace("density>=0.6700E+00", "timestep>=10"))
    done = subprocess.run([str(BIN / "dp3d-lmp"), str(again)], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    # the example is frictionless and elastic: its _histc is read (checked) but not needed
    assert "restart_histc is not needed, this scene's laws keep none" in (
        again / "output" / "log").read_text()
    assert read_coord(again / "restart").n_particles == read_coord(case / "gas200").n_particles
    # the restart starts from the state the signal stopped: its first row is the stopped
    # run's last. Positions have 12 digits (1.5e-16 m here); where the signal strikes just as
    # contacts form (0.4 Pa: overlaps of 3e-12 m) a force may move by 1e-4 relative
    # (measured: 6e-6 on 2 ranks, 7e-8 at SIGTERM)
    stopped = read_rows(out / "tstress")[-1]
    restarted = read_rows(again / "output" / "tstress")[0]
    assert restarted["density"] == pytest.approx(stopped["density"], rel=1e-9)
    for k in ("sig_xx", "sig_yy", "sig_zz"):
        assert restarted[k] == pytest.approx(stopped[k], rel=1e-3,
                                             abs=1e-9 * abs(stopped["sig_zz"])), k


@pytest.mark.scene
def test_signal_write_coord_asks_a_running_case_for_a_coord(example_copy, tmp_path):
    case, out = example_copy, tmp_path / "o"
    proc = _start([str(BIN / "dp3d-lmp"), str(case), "--out", str(out)])
    _wait_for_rows(out, 2, proc)
    asked = subprocess.run([str(BIN / "dp3d-lmp"), "signal", str(out), "write_coord"],
                           capture_output=True, text=True, timeout=60)
    assert asked.returncode == 0, asked.stdout + asked.stderr
    text = proc.communicate(timeout=300)[0]
    assert proc.returncode == 0, text                     # the run went on to its end
    log = (out / "log").read_text()
    # a _histc beside a _coord written off the schedule (the example writes none itself)
    assert re.search(r"wrote _\d{4}_histc", log), log[-800:]
    assert not (out / "dp3d_request").exists()


@pytest.mark.scene
def test_jobs_lists_a_running_case_then_how_it_ended(example_copy, tmp_path):
    """'dp3d-lmp jobs' (dp3D's mydp3D, lastdp3D): the case while it runs, then its end and
    how it ended, from the journal DP3D_LMP_JOBS_FILE names."""
    import os

    env = dict(os.environ, DP3D_LMP_JOBS_FILE=str(tmp_path / "jobs.jsonl"))
    case, out = example_copy, tmp_path / "o"
    proc = subprocess.Popen([str(BIN / "dp3d-lmp"), str(case), "--out", str(out)], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    _wait_for_rows(out, 2, proc)

    def jobs() -> str:
        done = subprocess.run([str(BIN / "dp3d-lmp"), "jobs"], capture_output=True, text=True,
                              timeout=60, env=env)
        assert done.returncode == 0, done.stderr
        return done.stdout

    assert "running since" in jobs() and str(case) in jobs()
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=120)
    listed = jobs()
    assert "running since" not in listed
    assert "stopped by SIGINT after" in listed and str(out) in listed


class _OneRank:
    def Get_rank(self) -> int:
        return 0

    def Get_size(self) -> int:
        return 1


def test_a_request_is_read_whole_and_at_the_last_chunk_at_once(tmp_path):
    """The request file appears whole (written aside, renamed: a case that read it while it
    was still empty took it for no request and deleted it, a CI failure), and the run's last
    chunk reads it without waiting for CHECK_EVERY chunks."""
    from dp3d_lmp.interrupts import CHECK_EVERY, REQUEST_FILE, RunControl, write_request

    (tmp_path / "log").write_text("a run's log\n")
    control = RunControl(tmp_path, _OneRank())
    control.restore()
    write_request(tmp_path, "write_coord")
    assert sorted(p.name for p in tmp_path.iterdir()) == [REQUEST_FILE, "log"]
    assert control.check() == set()                    # not yet CHECK_EVERY chunks
    assert control.check(last=True) == {"write_coord"}
    assert not (tmp_path / REQUEST_FILE).exists()
    write_request(tmp_path, "write_log")
    seen = [control.check() for _ in range(CHECK_EVERY)]
    assert seen.count({"write_log"}) == 1 and seen.count(set()) == CHECK_EVERY - 1
