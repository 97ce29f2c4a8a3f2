#!/usr/bin/env python3
"""full_disk_cli.py ODEVAL WORKDIR

A run that does not fit on its file system publishes nothing. On a tmpfs
mounted for the test (as root; skipped with the reason elsewhere, exit 77),
sized to hold a complete earlier `odeval convergence -p spring -i rk4` but
not that run's files beside those of a larger one (`-p spring`, every
integrator): the larger run must exit 4 naming a file of its own and the OS
error (ENOSPC), and leave the folder byte for byte as it was, with no
temporary. Given room, the same run then publishes every table, all of one
run; and once the file system is read-only, the run is refused before any
work, exit 4 again. Standard library only.
"""
import json
import os
import shutil
import subprocess
import sys

SKIP = 77
PAGE = 4096  # tmpfs gives each file whole pages


def snapshot(folder):
    files = {}
    for name in sorted(os.listdir(folder)):
        with open(os.path.join(folder, name), "rb") as f:
            files[name] = f.read()
    return files


def pages(files):
    return sum(-(-len(b) // PAGE) for b in files.values())


def odeval(binary, out, *args):
    return subprocess.run([binary, "convergence", "-p", "spring", *args, "--no-cache", "-q", "--out", out],
                          capture_output=True, text=True)


def main():
    binary, work = sys.argv[1:3]
    if os.geteuid() != 0:
        print("skipped: mounting a tmpfs needs root")
        return SKIP
    shutil.rmtree(work, ignore_errors=True)
    scratch, mount = os.path.join(work, "scratch"), os.path.join(work, "mnt")
    os.makedirs(mount)
    # The sizes of both runs' files, measured on the ordinary disk first.
    small, large = os.path.join(scratch, "small"), os.path.join(scratch, "large")
    for out, args in ((small, ["-i", "rk4"]), (large, [])):
        done = odeval(binary, out, *args)
        if done.returncode != 0:
            print(done.stderr)
            return 1
    small_pages, large_pages = pages(snapshot(small)), pages(snapshot(large))
    # Room for the earlier run and half of the larger one's files: the larger
    # run's temporaries cannot all sit beside the earlier run's files.
    size = (small_pages + large_pages // 2 + 1) * PAGE
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", mount],
                             capture_output=True, text=True)
    if mounted.returncode != 0:
        print(f"skipped: cannot mount a tmpfs here ({mounted.stderr.strip()})")
        return SKIP
    failures = []
    try:
        out = os.path.join(mount, "results")
        done = odeval(binary, out, "-i", "rk4")
        if done.returncode != 0:
            print(f"the earlier run did not fit in {size} bytes: exit {done.returncode}\n{done.stderr}")
            return 1
        before = snapshot(out)
        done = odeval(binary, out)
        print(f"tmpfs of {size} bytes; earlier run {small_pages} pages, larger run {large_pages} pages: "
              f"exit {done.returncode}; stderr: {done.stderr.strip()}")
        if done.returncode != 4:
            failures.append(f"exit status {done.returncode}, expected 4")
        names = [os.path.join(out, n) for n in snapshot(large)]
        if not any(f"cannot write {n}: No space left on device" in done.stderr for n in names):
            failures.append("stderr does not name one of the run's files and 'No space left on device'")
        if "nothing was published" not in done.stderr:
            failures.append("stderr does not say that nothing was published")
        after = snapshot(out)
        if after != before:
            changed = sorted(set(after) ^ set(before)) + sorted(n for n in after if n in before and after[n] != before[n])
            failures.append(f"the folder changed: {changed}")
        # Given room, the same run publishes every table, all of one run.
        subprocess.run(["mount", "-o", f"remount,size={(small_pages + large_pages + 16) * PAGE}", mount], check=True)
        done = odeval(binary, out)
        if done.returncode != 0:
            failures.append(f"with room: exit {done.returncode}: {done.stderr.strip()}")
        else:
            published = snapshot(out)
            if sorted(published) != sorted(snapshot(large)):
                failures.append(f"with room: the folder holds {sorted(published)}")
            runs = {(json.loads(published[n])["manifest"].get("run") or {}).get("id")
                    for n in published if n.endswith(".json")}
            if len(runs) != 1 or None in runs:
                failures.append(f"with room: the tables carry the run ids {sorted(map(str, runs))}")
        # A folder that cannot be written to is refused before any work: exit 4.
        subprocess.run(["mount", "-o", "remount,ro", mount], check=True)
        done = odeval(binary, out)
        if done.returncode != 4 or f"output folder {out}: cannot write in it (Read-only file system)" not in done.stderr:
            failures.append(f"read-only: exit {done.returncode}, stderr {done.stderr.strip()}")
    finally:
        if subprocess.run(["umount", mount]).returncode != 0:
            subprocess.run(["umount", "-l", mount])
    for f in failures:
        print("FAIL:", f)
    if not failures:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
