"""odeval report: plots, an HTML page and a Markdown summary from the tables
that the odeval studies write (JSON, schema version 1).

The report reads only those files; it never re-runs any physics.

    python3 -m odeval_report results     # writes results/report/ (or: odeval report results)

Importable: odeval_report.cli.main(["results"]) returns the exit status.
"""
