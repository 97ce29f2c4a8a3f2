"""odeval report: plots, an HTML page and a Markdown summary from the tables
that the odeval studies write (JSON, schema version 1).

The report reads only those files; it never re-runs any physics.
"""
