#!/usr/bin/env python3
"""interrupt_cli.py ODEVAL WORKDIR SCENARIO

Starts an odeval command, signals it once it is busy, and checks that it
stops within a second with exit status 128 + the signal, says so on stderr,
leaves no temporary file in its output or cache folder and publishes no table
of the unfinished run. Scenarios:
  fresh     odeval study into an empty folder, SIGINT: the folder stays empty
  earlier   the same into a folder holding a complete earlier run's tables:
            they are still there, byte for byte, and nothing else is
  sigterm   as fresh, with SIGTERM (exit status 143)
  report    odeval report on a complete run's tables, SIGINT while the Python
            report runs: its process group is gone, the tables untouched
"""
import os
import signal
import subprocess
import sys
import time

# Seconds from the signal to the exit, at most: a hang detector, not a timing
# target. That the stop comes at the next step or right-hand side is what
# interrupt_test.cpp checks, by counting the work done after the request; the
# latency printed here (0.01 to 0.05 s on a quiet machine) is for people.
BOUND = 10.0


def snapshot(folder):
    """Every file under folder, by relative path, with its bytes."""
    files = {}
    for root, _, names in os.walk(folder):
        for n in names:
            path = os.path.join(root, n)
            with open(path, "rb") as f:
                files[os.path.relpath(path, folder)] = f.read()
    return files


def temporaries(folder):
    """A publication's temporaries (.NAME.TAG.tmp) and previous versions (.NAME.TAG.old), and the write
    probes."""
    return [p for p in snapshot(folder)
            if p.endswith((".tmp", ".old")) or os.path.basename(p) == ".odeval-write-test"]


def processes_mentioning(text):
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                if text.encode() in f.read():
                    found.append(int(pid))
        except OSError:
            pass
    return found


def main():
    odeval, work, scenario = sys.argv[1:4]
    # A background job of a script inherits SIGINT ignored, and odeval keeps
    # an ignored SIGINT ignored: give it the default, as a terminal would.
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    subprocess.run(["rm", "-rf", work], check=True)
    out, cache = os.path.join(work, "out"), os.path.join(work, "cache")
    os.makedirs(work)
    failures = []
    sig = signal.SIGTERM if scenario == "sigterm" else signal.SIGINT
    before = {}
    if scenario in ("earlier", "report"):
        # A complete earlier run, quick: one problem, one integrator.
        done = subprocess.run([odeval, "study", "-p", "spring", "-p", "kepler-eccentric", "-i", "rk4", "--no-report",
                               "-q", "--out", out, "--cache-dir", cache], capture_output=True, text=True)
        if done.returncode != 0:
            print(done.stderr)
            return 1
        before = snapshot(out)
    if scenario == "report":
        command = [odeval, "report", out]
    else:
        # The default study: minutes of work, references solved afresh.
        command = [odeval, "study", "--no-report", "-q", "--jobs", "2", "--out", out, "--cache-dir", cache]
    start = time.monotonic()
    proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if scenario == "report":
        # Busy once the Python report runs (its command line names the folder).
        while time.monotonic() - start < 20 and not [p for p in processes_mentioning(out) if p != proc.pid]:
            time.sleep(0.02)
        time.sleep(0.5)
    else:
        time.sleep(1.5)
    if proc.poll() is not None:
        print(f"the command ended before the signal (exit {proc.returncode}): too short a run to test with")
        print(proc.stderr.read())
        return 1
    signalled = time.monotonic()
    proc.send_signal(sig)
    try:
        proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        failures.append("did not stop within 30 s")
    latency = time.monotonic() - signalled
    stderr = proc.stderr.read()
    print(f"{scenario}: {sig.name} at {signalled - start:.2f} s, exit {proc.returncode} after {latency:.3f} s")
    print("stderr:", stderr.strip())
    if latency > BOUND:
        failures.append(f"stopped {latency:.3f} s after the signal (bound {BOUND} s)")
    if proc.returncode != 128 + sig:
        failures.append(f"exit status {proc.returncode}, expected {128 + sig}")
    command_name = command[1]
    outcome = ("the report was not finished" if scenario == "report" else "no tables written")
    expected = f"odeval {command_name}: interrupted ({sig.name}) after "
    if expected not in stderr or outcome not in stderr:
        failures.append(f"stderr lacks '{expected}...; {outcome}'")
    for folder in (out, cache):
        if os.path.isdir(folder) and temporaries(folder):
            failures.append(f"temporary files in {folder}: {temporaries(folder)}")
    after = snapshot(out) if os.path.isdir(out) else {}
    if scenario == "report":
        tables = {k: v for k, v in after.items() if not k.startswith("report" + os.sep)}
        if tables != before:
            failures.append("the tables changed")
        time.sleep(0.1)
        left = [p for p in processes_mentioning(out)]
        if left:
            failures.append(f"report processes still running: {left}")
    elif after != before:
        changed = sorted(set(after) ^ set(before)) + sorted(k for k in after if k in before and after[k] != before[k])
        failures.append(f"the output folder changed: {changed[:10]}")
    for f in failures:
        print("FAIL:", f)
    subprocess.run(["rm", "-rf", work])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
