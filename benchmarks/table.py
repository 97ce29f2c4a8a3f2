#!/usr/bin/env python3
"""Runs odeval_benchmarks with repetitions and prints one Markdown table.

For every case: nanoseconds per particle-step (the median over the
repetitions) and its ratio to the hand-written raw loop measured in the same
run on the same case (on the undamped cloths, to the undamped raw loop, the
one with the elastic force Odeint's symplectic steppers are given), and the
same per force evaluation. Standard library only.

    benchmarks/table.py build/bench/benchmarks/odeval_benchmarks
    benchmarks/table.py BINARY --repetitions 9 --min-time 0.2 --filter cloth64
    benchmarks/table.py --json results.json      # re-print a saved run
    benchmarks/table.py BINARY --page docs/performance.md   # replace the page's measured tables
    benchmarks/table.py BINARY --filter 'xpbd|^raw/symplectic-euler/cloth(64|256)$' --xpbd-page docs/performance.md
    benchmarks/table.py BINARY --filter "$(benchmarks/table.py --float-filter)" --float-page docs/performance.md

The xpbd rows also get a table of their own: nanoseconds per particle and
constraint sweep (one sweep visits every spring once, as the raw loop's force
pass does once a particle-step), its ratio to the raw loop's particle-step and
to the same setting with the springs in the case's own order.

The float rows ("<case>-float": the same system in single precision) get a
table of their own too: each beside its double row of the same run, the ratio
float / double per particle-step, and whether it meets the target that
FLOAT_TARGETS states for its spring kernel.
"""

import argparse
import contextlib
import datetime
import io
import os
import json
import math
import platform
import re
import subprocess
import sys
import tempfile
from pathlib import Path

CASE_ORDER = [
    "cloth16", "cloth64", "cloth256", "rope",
    "cloth16-undamped", "cloth64-undamped", "cloth256-undamped",
    "cloth16-grid", "cloth64-grid", "cloth256-grid", "cloth64-grid-sse2", "cloth256-grid-sse2",
    "cloth64-grid-undamped", "cloth256-grid-undamped",
    "nbody3", "nbody100", "nbody1000", "cloth65-grid", "cloth128-grid",
]
CASE_ORDER += [case + "-float" for case in CASE_ORDER if case.startswith("cloth") and "undamped" not in case]
FAMILY_ORDER = ["raw", "force", "core", "odeint", "gsl", "cvode"]
CORE_ORDER = [
    "explicit-euler", "symplectic-euler", "symplectic-euler-x", "velocity-verlet", "rk4", "forest-ruth",
    "implicit-euler", "implicit-euler-fresh-matrix", "implicit-midpoint", "implicit-midpoint-fresh-matrix",
    "implicit-euler-linear",
]
# The xpbd rows (benchmarks/xpbd_benchmarks.cpp): settings, then the same
# settings with the springs reordered (a "+springs-..." suffix).
XPBD_SETTINGS = [
    "xpbd:substeps=1,iterations=10", "xpbd:substeps=10,iterations=1",
    "xpbd:substeps=1,iterations=1", "xpbd:substeps=4,iterations=4",
]
XPBD_ORDERS = ["", "+springs-by-family", "+springs-coloured", "+springs-shuffled"]
XPBD_ORDER_LABELS = {"": "as built", "+springs-by-family": "by family", "+springs-coloured": "coloured",
                     "+springs-shuffled": "shuffled"}
CORE_ORDER += [setting + order for order in XPBD_ORDERS for setting in XPBD_SETTINGS]

# The float table: what is measured, (family, method) of its rows; the spring kernels, a case's suffix; and the
# target float / double per particle-step of each kernel (docs/performance.md, "Float and double", derives them).
FLOAT_MEASURES = [("spring force alone", "force", "springs"), ("acceleration evaluation", "force", "core"),
                  ("symplectic Euler step", "core", "symplectic-euler")]
FLOAT_KERNELS = [("edge list", ""), ("stencil, AVX2", "-grid"), ("stencil, SSE2", "-grid-sse2")]
FLOAT_SIZES = ["cloth64", "cloth256"]
# The stencil kernel's spring force at other row lengths (benchmarks/force_benchmarks.cpp, kRowLengthCases).
FLOAT_ROW_LENGTH_SIZES = ["cloth65", "cloth128"]
FLOAT_TARGETS = {"": 0.8, "-grid": 0.6, "-grid-sse2": 0.6}


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("binary", nargs="?", help="path to odeval_benchmarks")
    parser.add_argument("--repetitions", type=int, default=5, help="repetitions per benchmark (default 5; medians)")
    parser.add_argument("--min-time", type=float, default=0.1, help="seconds per repetition (default 0.1)")
    parser.add_argument("--filter", default="", help="--benchmark_filter regex (default: every benchmark)")
    parser.add_argument("--no-interleave", action="store_true",
                        help="run each benchmark's repetitions back to back (default: Google Benchmark's random "
                             "interleaving, so that a change in the machine's speed during the run moves every "
                             "figure alike instead of the ratios)")
    parser.add_argument("--json", type=Path, help="read this saved JSON output instead of running")
    parser.add_argument("--save", type=Path, help="also keep the raw JSON output here")
    parser.add_argument("--page", type=Path,
                        help="replace the part of this Markdown page between the markers "
                             f"'{PAGE_BEGIN}' and '{PAGE_END}' with the table, and the part between "
                             f"'{XPBD_BEGIN}' and '{XPBD_END}' (if the page has them) with the xpbd table, and "
                             f"the part between '{FLOAT_BEGIN}' and '{FLOAT_END}' (if the page has them) with the "
                             "float table, instead of printing them")
    parser.add_argument("--float-page", type=Path,
                        help=f"replace only the part of this page between '{FLOAT_BEGIN}' and '{FLOAT_END}' with the "
                             "float table (for a run filtered to the float rows and their double rows)")
    parser.add_argument("--float-filter", action="store_true",
                        help="print the --benchmark_filter regex of the float table's rows and exit")
    parser.add_argument("--xpbd-page", type=Path,
                        help=f"replace only the part of this page between '{XPBD_BEGIN}' and '{XPBD_END}' with the "
                             "xpbd table (for a run filtered to the xpbd rows and their raw loops)")
    args = parser.parse_args()
    if args.float_filter:
        return args
    if (args.binary is None) == (args.json is None):
        parser.error("give either the benchmark binary or --json FILE")
    if sum(bool(page) for page in (args.page, args.xpbd_page, args.float_page)) > 1:
        parser.error("give one of --page, --xpbd-page and --float-page")
    return args


PAGE_BEGIN = "<!-- benchmarks/table.py: begin -->"
PAGE_END = "<!-- benchmarks/table.py: end -->"
XPBD_BEGIN = "<!-- benchmarks/table.py xpbd: begin -->"
XPBD_END = "<!-- benchmarks/table.py xpbd: end -->"
FLOAT_BEGIN = "<!-- benchmarks/table.py float: begin -->"
FLOAT_END = "<!-- benchmarks/table.py float: end -->"


def has_markers(text, begin, end):
    return text.count(begin) == 1 and text.count(end) == 1 and text.index(begin) < text.index(end)


def replace_between(page, text, begin, end, table):
    if not has_markers(text, begin, end):
        sys.exit(f"table.py: error: {page} must hold the markers {begin} and {end} once each, in that order")
    head, rest = text.split(begin)
    _, tail = rest.split(end)
    return f"{head}{begin}\n{table.strip()}\n{end}{tail}"


def replace_in_page(page, blocks):
    """The page with its measured parts replaced (never appended to), written through a temporary file.
    blocks: [(begin, end, table)]."""
    text = page.read_text(encoding="utf-8")
    for begin, end, table in blocks:
        text = replace_between(page, text, begin, end, table)
    temporary = page.with_name(page.name + ".tmp")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, page)


def run_benchmarks(args):
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "benchmarks.json"
        command = [
            args.binary,
            f"--benchmark_repetitions={args.repetitions}",
            "--benchmark_report_aggregates_only=true",
            f"--benchmark_min_time={args.min_time}",
            f"--benchmark_out={out}",
            "--benchmark_out_format=json",
        ]
        if not args.no_interleave:
            command.append("--benchmark_enable_random_interleaving=true")
        if args.filter:
            command.append(f"--benchmark_filter={args.filter}")
        # The console report goes to stderr as progress; stdout is the table.
        status = subprocess.run(command, stdout=sys.stderr, check=False).returncode
        if status != 0:
            sys.exit(f"table.py: {args.binary} exited with status {status}")
        text = out.read_text()
    if args.save:
        args.save.write_text(text)
    return json.loads(text)


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def medians(report, aggregate="median"):
    """{(family, method, case): counters} from the median aggregates (or another: "cv", the coefficient of
    variation over the repetitions); failed runs as a list."""
    results, failures = {}, []
    for b in report["benchmarks"]:
        if b.get("error_occurred"):
            failures.append(f"{b['name']}: {b.get('error_message', 'error')}")
            continue
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != aggregate:
            continue
        if b.get("run_type") != "aggregate" and aggregate != "median":
            continue
        # A benchmark with a fixed iteration count carries it in its name (CVODE's).
        run_name = re.sub(r"/iterations:[0-9]+$", "", b["run_name"])
        family, method, case = run_name.split("/", 2)
        results[(family, method, case)] = b
    return results, failures


def baseline_key(case):
    # A grid case (the stencil kernel) against the raw edge loop of the same cloth.
    case = case.replace("-grid", "").replace("-sse2", "").replace("-float", "")
    if case.endswith("-undamped"):
        return ("raw", "symplectic-euler-elastic", case)
    return ("raw", "symplectic-euler", case)


def sort_key(key):
    family, method, _ = key
    method_rank = CORE_ORDER.index(method) if method in CORE_ORDER else 0
    if family == "raw":
        method_rank = 0 if method == "symplectic-euler" else 1
    if family == "force":
        method_rank = {"raw": 0, "core": 1}.get(method, 2)
    return (FAMILY_ORDER.index(family), method_rank, method)


def label(family, method):
    if family == "raw":
        return "raw loop, symplectic Euler" + (" (elastic force only)" if method.endswith("-elastic") else "")
    if family == "force" and method == "springs":
        return "spring force only (core)"
    if family == "force":
        return f"acceleration evaluation only ({method})"
    if family == "core":
        for order in XPBD_ORDERS[1:]:
            if method.endswith(order):
                return f"core {method.removesuffix(order)} (springs {XPBD_ORDER_LABELS[order]})"
        return f"core {method}"
    return f"{family} {method}"


def ns(seconds):
    return f"{seconds * 1e9:.3g}" if seconds < 1e-6 else f"{seconds * 1e9:.0f}"


def ratio(value, base):
    return f"{value / base:.2f}" if base else "-"


def print_header(report):
    context = report["context"]
    date = context.get("date", datetime.datetime.now().isoformat())
    caches = ", ".join(f"L{c['level']} {c['type'].lower()} {c['size'] // 1024} KiB"
                       for c in context.get("caches", []) if c.get("type") != "Instruction")
    load = ", ".join(f"{x:.1f}" for x in context.get("load_avg", []))
    print(f"Machine: {cpu_model()}, {context.get('num_cpus', '?')} CPUs (shared; load average {load} at the start), "
          f"{context.get('mhz_per_cpu', '?')} MHz{', caches ' + caches if caches else ''}; compiler {context.get('compiler', '?')}, "
          f"flags `{context.get('compile_flags', '?')}`; Google Benchmark "
          f"{context.get('library_build_type', '?')} build (Debian's package reports debug; it does not compile "
          f"the measured code); {date}.")


def print_table(report):
    results, failures = medians(report)
    print_header(report)
    print("Medians of the repetitions; ns per particle-step; x raw: ratio to the raw loop of the same run "
          "(undamped cloths: to the undamped raw loop, elastic force only).")
    print()
    print("| case | method | evals/step | ns/particle-step | x raw | ns/particle-eval | x raw per eval |")
    print("|---|---|---|---|---|---|---|")
    cases = sorted({k[2] for k in results}, key=lambda c: CASE_ORDER.index(c) if c in CASE_ORDER else 99)
    for case in cases:
        base = results.get(baseline_key(case))
        base_step = base["particle_step"] if base else 0
        base_eval = base["particle_eval"] if base else 0
        for key in sorted((k for k in results if k[2] == case), key=sort_key):
            b = results[key]
            evals = "-" if key[0] == "force" else f"{b['evals_per_step']:.3g}"
            print(f"| {case} | {label(key[0], key[1])} | {evals} | {ns(b['particle_step'])} | "
                  f"{ratio(b['particle_step'], base_step)} | {ns(b['particle_eval'])} | "
                  f"{ratio(b['particle_eval'], base_eval)} |")
    print()
    print_scaling(results)
    for f in failures:
        print(f"- FAILED: {f}")


def print_scaling(results):
    """The figures the performance targets name: flatness in N of the spring systems, the grid kernel's speed-up,
    N^2 of gravitation, and CVODE's cost per right-hand-side evaluation against the bare force evaluation."""
    for (family, method, case), b in sorted(results.items()):
        force = results.get(("force", "raw", case))
        if family == "cvode" and force:
            print(f"- cvode {method} on {case}: ns/particle-eval / bare force evaluation (raw) = "
                  f"{b['particle_eval'] / force['particle_eval']:.2f}")
    for method in CORE_ORDER:
        a, b = results.get(("core", method, "cloth64")), results.get(("core", method, "cloth256"))
        if a and b:
            print(f"- core {method}: ns/particle-step cloth256 / cloth64 = {b['particle_step'] / a['particle_step']:.2f}")
    for size in ("cloth64", "cloth256"):
        for method, what in (("core", "acceleration evaluation"), ("springs", "spring force alone")):
            for suffix in ("", "-undamped"):
                edge = results.get(("force", method, size + suffix))
                for kernel in ("-grid", "-grid-sse2"):
                    grid = results.get(("force", method, size + kernel + suffix))
                    if edge and grid:
                        print(f"- {what} on {size + suffix}: edge list / stencil kernel"
                              f"{' (baseline SSE2)' if kernel.endswith('sse2') else ''} = "
                              f"{edge['particle_eval'] / grid['particle_eval']:.2f}")
    for (family, method, case), b in sorted(results.items()):
        kept = results.get((family, method.removesuffix("-fresh-matrix"), case))
        if family == "core" and method.endswith("-fresh-matrix") and kept:
            print(f"- core {method.removesuffix('-fresh-matrix')} on {case}: ns/particle-step with a fresh Newton "
                  f"matrix every step / with the kept matrix = {b['particle_step'] / kept['particle_step']:.2f}")
    for method in CORE_ORDER:
        a, b = results.get(("core", method, "nbody100")), results.get(("core", method, "nbody1000"))
        if a and b:
            exponent = math.log10((b["particle_step"] * 1000) / (a["particle_step"] * 100))
            print(f"- core {method}: step time ~ N^{exponent:.2f} from N = 100 to 1000")


def xpbd_split(method):
    """(setting, order suffix) of an xpbd row's method, or None."""
    for order in reversed(XPBD_ORDERS):  # the empty suffix last
        setting = method.removesuffix(order) if order else method
        if setting in XPBD_SETTINGS and (not order or method.endswith(order)):
            return setting, order
    return None


def print_xpbd_table(report):
    """Per particle and constraint sweep against the raw loop's particle-step, and the cost of the spring order."""
    results, _ = medians(report)
    rows = {k: b for k, b in results.items() if k[0] == "core" and xpbd_split(k[1])}
    if not rows:
        return
    print_header(report)
    print("Medians of the repetitions. ns/particle-sweep: time / (steps particles substeps iterations), one "
          "Gauss-Seidel sweep over every spring per particle; x raw per sweep: that over the raw loop's "
          "ns/particle-step of the same run (one force pass over the same springs); x as built: over the same "
          "setting with the springs in the case's own order (cell by cell).")
    print()
    print("| case | setting | springs | sweeps/step | ns/particle-step | ns/particle-sweep | x raw per sweep | "
          "x as built |")
    print("|---|---|---|---|---|---|---|---|")
    cases = sorted({k[2] for k in rows}, key=lambda c: CASE_ORDER.index(c) if c in CASE_ORDER else 99)
    for case in cases:
        base = results.get(baseline_key(case))
        base_step = base["particle_step"] if base else 0
        for key in sorted((k for k in rows if k[2] == case), key=lambda k: (XPBD_ORDERS.index(xpbd_split(k[1])[1]),
                                                                            XPBD_SETTINGS.index(xpbd_split(k[1])[0]))):
            b = rows[key]
            setting, order = xpbd_split(key[1])
            built = rows.get(("core", setting, case))
            substeps, iterations = (int(v.split("=")[1]) for v in setting.split(":")[1].split(","))
            print(f"| {case} | {substeps} x {iterations} | {XPBD_ORDER_LABELS[order]} | {substeps * iterations} | "
                  f"{ns(b['particle_step'])} | {ns(b['particle_sweep'])} | {ratio(b['particle_sweep'], base_step)} | "
                  f"{ratio(b['particle_sweep'], built['particle_sweep'] if built else 0)} |")
    print()


def float_filter():
    """The --benchmark_filter of the float table's rows and their double rows."""
    kernels = "|".join(suffix for _, suffix in FLOAT_KERNELS if suffix)
    sizes = "|".join(size.removeprefix("cloth") for size in FLOAT_SIZES)
    methods = "|".join(f"{family}/{method}" for _, family, method in FLOAT_MEASURES)
    rows = "|".join(size.removeprefix("cloth") for size in FLOAT_ROW_LENGTH_SIZES)
    return f"^({methods})/cloth({sizes})({kernels})?(-float)?$|^force/springs/cloth({rows})-grid(-float)?$"


def print_float_table(report):
    """Float beside double: per particle-step, the ratio, and the target of the row's spring kernel."""
    results, _ = medians(report)
    spread, _ = medians(report, "cv")
    rows = []
    combinations = [(size, kernel, suffix, measure, family, method) for size in FLOAT_SIZES
                    for kernel, suffix in FLOAT_KERNELS for measure, family, method in FLOAT_MEASURES]
    combinations += [(size, FLOAT_KERNELS[1][0], FLOAT_KERNELS[1][1], *FLOAT_MEASURES[0])
                     for size in FLOAT_ROW_LENGTH_SIZES]
    for size, kernel, suffix, measure, family, method in combinations:
        double = results.get((family, method, size + suffix))
        single = results.get((family, method, size + suffix + "-float"))
        if double and single:
            rows.append((size, kernel, suffix, measure, family, method, double, single))
    if not rows:
        return
    print_header(report)
    print("Medians of the repetitions, ns per particle-step (one force evaluation, or one step); float / double: "
          "the ratio of the two medians of the same run; spread: the larger coefficient of variation of the two "
          "rows over the repetitions; target: the most float / double may be for the row's spring kernel.")
    print()
    print("| case | springs | measured | double | float | float / double | spread | target | met |")
    print("|---|---|---|---|---|---|---|---|---|")
    for size, kernel, suffix, measure, family, method, double, single in rows:
        r = single["particle_step"] / double["particle_step"]
        cvs = [spread.get((family, method, case)) for case in (size + suffix, size + suffix + "-float")]
        cv = f"{100 * max(c['particle_step'] for c in cvs):.1f}%" if all(cvs) else "-"
        target = FLOAT_TARGETS[suffix]
        print(f"| {size} | {kernel} | {measure} | {ns(double['particle_step'])} | {ns(single['particle_step'])} | "
              f"{r:.2f} | {cv} | {target:.2f} | {'yes' if r <= target else 'no'} |")
    print()


def captured(print_function, report):
    table = io.StringIO()
    with contextlib.redirect_stdout(table):
        print_function(report)
    return table.getvalue()


def main():
    args = parse_args()
    if args.float_filter:
        print(float_filter())
        return
    page = args.page or args.xpbd_page or args.float_page
    if page and not page.is_file():
        option = "--page" if args.page else "--xpbd-page" if args.xpbd_page else "--float-page"
        sys.exit(f"table.py: error: {option} {page}: no such file")
    report = json.loads(args.json.read_text()) if args.json else run_benchmarks(args)
    if not page:
        print_table(report)
        print_xpbd_table(report)
        print_float_table(report)
        return
    # The page's optional sections: (option given, its markers, its table, what the option needs).
    sections = [(args.float_page, FLOAT_BEGIN, FLOAT_END, captured(print_float_table, report), "float",
                 "--float-page: the run has no float rows beside their double rows"),
                (args.xpbd_page, XPBD_BEGIN, XPBD_END, captured(print_xpbd_table, report), "xpbd",
                 "--xpbd-page: the run has no xpbd rows")]
    for asked, begin, end, table, name, missing in sections:
        if asked:
            if not table:
                sys.exit(f"table.py: error: {missing}")
            replace_in_page(page, [(begin, end, table)])
            print(f"table.py: replaced the {name} table in {page}")
            return
    blocks = [(PAGE_BEGIN, PAGE_END, captured(print_table, report))]
    text = page.read_text(encoding="utf-8")
    # The main table first, then the xpbd and float sections where the page has their markers.
    for _, begin, end, table, _, _ in reversed(sections):
        if table and has_markers(text, begin, end):
            blocks.append((begin, end, table))
    replace_in_page(page, blocks)
    print(f"table.py: replaced the measured table{'s' if len(blocks) > 1 else ''} in {page}")

if __name__ == "__main__":
    main()
