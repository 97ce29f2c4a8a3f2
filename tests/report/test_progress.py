"""The report's progress line: with --progress and stderr a terminal, the studies' line (label, bar,
done/total) ends on every figure job done; without a terminal, or without --progress, nothing but
the closing line is written (a log or a pipe gets no carriage returns)."""

import os
import pty
import re
import subprocess

from test_report import REPORT_COMMAND, report_environment, write_synthetic_results


def run_with_terminal_stderr(*args):
    """(exit status, what the terminal on stderr received) of python3 -m odeval_report ARGS."""
    leader, follower = pty.openpty()
    try:
        done = subprocess.run([*REPORT_COMMAND, *args], stdout=subprocess.DEVNULL, stderr=follower, timeout=300,
                              env=report_environment(ODEVAL_REPORT_JOBS="1"), check=False)
        os.close(follower)
        follower = None
        chunks = []
        while True:
            try:
                chunk = os.read(leader, 65536)
            except OSError:  # the terminal closed: all read
                break
            if not chunk:
                break
            chunks.append(chunk)
        return done.returncode, b"".join(chunks).decode("utf-8", "replace")
    finally:
        if follower is not None:
            os.close(follower)
        os.close(leader)


def test_progress_counts_every_figure_job_on_a_terminal(tmp_path):
    results = write_synthetic_results(str(tmp_path / "results"))
    status, seen = run_with_terminal_stderr(results, "--progress")
    assert status == 0, seen
    counts = [tuple(map(int, m)) for m in re.findall(r"report +\[[#.]{30}\] (\d+)/(\d+)", seen)]
    assert counts, seen
    total = counts[0][1]
    assert total > 1
    assert [done for done, _ in counts] == list(range(total + 1))  # 0 first, then one per job
    assert all(t == total for _, t in counts)


def test_no_progress_without_the_flag_or_without_a_terminal(tmp_path):
    results = write_synthetic_results(str(tmp_path / "results"))
    status, seen = run_with_terminal_stderr(results)
    assert status == 0, seen
    assert "[" not in seen and "\r" not in seen
    piped = subprocess.run([*REPORT_COMMAND, results, "--progress"], capture_output=True, text=True, timeout=300,
                           env=report_environment(ODEVAL_REPORT_JOBS="2"), check=False)
    assert piped.returncode == 0, piped.stderr
    assert "\r" not in piped.stderr and "[" not in piped.stderr, piped.stderr
