"""The sweep's scheduler with a small fake member command (scheduler logic only; the real pipeline runs in
test_sweep / test_resume): parallel workers, failure isolation, skipping finished members, busy members."""

from __future__ import annotations

import fcntl
import shutil
import sys
import time
from pathlib import Path

from contraction.steps.rundir import member_state
from contraction.studies.study import run_members, summary_lines

FAKE = r'''
import pathlib, sys, time
d = pathlib.Path(sys.argv[1])
time.sleep(1.0)
if (d / "fail").exists():
    print(f"contraction: error: step coupled failed: boom (see {d / 'log.coupled'})", file=sys.stderr)
    sys.exit(1)
(d / "analysis").mkdir(exist_ok=True)
(d / "analysis" / "summary.json").write_text("{}")
(d / ".done").mkdir(exist_ok=True)
(d / ".done" / "member").write_text("done\n")
'''


def _members(tmp_path: Path, n: int) -> list[Path]:
    dirs = []
    for k in range(n):
        d = tmp_path / f"u2.5-crosslinked-s{k + 1}"
        d.mkdir()
        dirs.append(d)
    return dirs


def test_parallel_isolated_resumable(tmp_path):
    script = tmp_path / "fake_member.py"
    script.write_text(FAKE)
    dirs = _members(tmp_path, 4)
    (dirs[1] / "fail").touch()

    def command(d: Path, np: int) -> list[str]:
        return [sys.executable, str(script), str(d)]

    t0 = time.perf_counter()
    results, stopped = run_members(dirs, jobs=4, np=1, progress=False, command=command)
    elapsed = time.perf_counter() - t0
    assert not stopped
    assert [r.status for r in results] == ["finished", "failed", "finished", "finished"]
    assert elapsed < 3.5, f"4 one-second members on 4 workers took {elapsed:.1f} s"
    assert results[1].log == str(dirs[1] / "log.coupled") and "boom" in results[1].reason
    assert member_state(dirs[1]).state == "failed" and member_state(dirs[0]).state == "finished"
    assert member_state(dirs[1]).log == str(dirs[1] / "log.coupled")
    lines = summary_lines("t", results)
    assert "3 finished now, 0 already finished, 1 failed" in lines[0]
    assert any(dirs[1].name in ln and "log.coupled" in ln for ln in lines[1:])

    (dirs[1] / "fail").unlink()
    results, _ = run_members(dirs, jobs=2, np=1, progress=False, command=command)
    assert [r.status for r in results] == ["skipped", "finished", "skipped", "skipped"]
    assert (dirs[0] / "log.sweep").read_text().count("==> ") == 1


def test_member_run_elsewhere_is_busy(tmp_path):
    script = tmp_path / "fake_member.py"
    script.write_text(FAKE)
    (d,) = _members(tmp_path, 1)
    with open(d / ".sweep.lock", "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        results, _ = run_members([d], jobs=1, np=1, progress=False,
                                 command=lambda d, np: [sys.executable, str(script), str(d)])
    assert results[0].status == "busy"
    assert not (d / ".done").exists()


SLEEPER = r'''
import os, pathlib, sys, time
d = pathlib.Path(sys.argv[1])
(d / "pid").write_text(str(os.getpid()))
time.sleep(60)
'''

DRIVER = r'''
import sys
from pathlib import Path
from contraction.studies.study import run_members
dirs = [Path(p) for p in sys.argv[2:]]
results, stopped = run_members(dirs, jobs=1, np=1, progress=False,
                               command=lambda d, np: [sys.executable, sys.argv[1], str(d)])
print("stopped" if stopped else "not stopped", " ".join(r.status for r in results))
'''


def test_stopped_sweep_stops_its_members(tmp_path):
    import os
    import signal
    import subprocess

    (tmp_path / "sleeper.py").write_text(SLEEPER)
    (tmp_path / "driver.py").write_text(DRIVER)
    dirs = _members(tmp_path, 2)
    proc = subprocess.Popen([sys.executable, str(tmp_path / "driver.py"), str(tmp_path / "sleeper.py"),
                             *map(str, dirs)], stdout=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 30
    while not (dirs[0] / "pid").is_file() and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    out, _ = proc.communicate(timeout=30)
    assert out.split() == ["stopped", "failed", "cancelled"]
    pid = int((dirs[0] / "pid").read_text())
    time.sleep(0.2)
    try:
        os.kill(pid, 0)
        alive = open(f"/proc/{pid}/stat").read().split()[2] != "Z"
    except ProcessLookupError:
        alive = False
    assert not alive, "the member's process outlived the stopped sweep"
    assert not (dirs[1] / "pid").exists()


FLOW_FAKE = r'''
import pathlib, sys, time
d = pathlib.Path(sys.argv[1])
(d / "started").write_text(repr(time.time()))
time.sleep(0.6)                                   # its flow step
(d / ".done").mkdir(exist_ok=True)
(d / ".done" / "flow").write_text(repr(time.time()))
time.sleep(2.0)                                   # its coupled run
(d / ".done" / "member").write_text(repr(time.time()))
'''


def _stamp(d: Path, name: str) -> float:
    return float((d / name).read_text()) if name == "started" else float((d / ".done" / name).read_text())


def test_a_worker_does_not_wait_on_a_flow_another_computes(tmp_path):
    """Members A1, A2 share flow A, B1 has flow B; with 2 workers the second takes B1, not A2 (which would
    only wait on A's lock), and A2 starts once A1's flow step is done, before A1 ends."""
    script = tmp_path / "flow_fake.py"
    script.write_text(FLOW_FAKE)
    a1, a2, b1 = (tmp_path / n for n in ("u2.5-crosslinked-s1", "u2.5-crosslinked-s2", "u2.5-base-s1"))
    for d in (a1, a2, b1):
        d.mkdir()
    results, _ = run_members([a1, a2, b1], jobs=2, np=1, progress=False,
                             command=lambda d, np: [sys.executable, str(script), str(d)],
                             flow_of={a1: "A", a2: "A", b1: "B"})
    assert [r.status for r in results] == ["finished"] * 3
    assert _stamp(b1, "started") < _stamp(a1, "flow") < _stamp(a2, "started"), \
        "the second worker took A2 and waited on flow A instead of starting B1"

    # only members of a flow being computed left: the free worker waits for the flow step, not the member
    for d in (a1, a2):
        shutil.rmtree(d)
        d.mkdir()
    results, _ = run_members([a1, a2], jobs=2, np=1, progress=False,
                             command=lambda d, np: [sys.executable, str(script), str(d)],
                             flow_of={a1: "A", a2: "A"})
    assert [r.status for r in results] == ["finished"] * 2
    assert _stamp(a1, "flow") <= _stamp(a2, "started") < _stamp(a1, "member")
