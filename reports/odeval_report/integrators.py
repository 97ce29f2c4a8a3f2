"""The integrators a results folder was run with, as its tables' manifests list
them ("integrators": name, order, order_velocity_dependent, symplectic): the
order in which figures and tables list methods comes from the runs, not from
a list kept here, so a new integrator or a plugin is listed like the others."""

import os
from dataclasses import dataclass

from .tables import ReportError

EXPECTED = ('an object with "name" (text), "order" and "order_velocity_dependent" (whole numbers >= 1, or null) '
            'and "symplectic" (true, false or null)')


@dataclass(frozen=True)
class Integrator:
    name: str
    order: int = None
    order_velocity_dependent: int = None
    symplectic: bool = None


def _order(value):
    return value is None or (isinstance(value, int) and not isinstance(value, bool) and value >= 1)


def manifest_integrators(manifest, where):
    """The manifest's integrators in its order; ReportError naming `where` on a malformed entry."""
    listed = manifest.get("integrators")
    if listed is None:
        return []
    if not isinstance(listed, list):
        raise ReportError(f"{where}: manifest \"integrators\" must be a list of {EXPECTED}")
    found = []
    for index, entry in enumerate(listed):
        if not (isinstance(entry, dict) and isinstance(entry.get("name"), str) and entry["name"]
                and _order(entry.get("order")) and _order(entry.get("order_velocity_dependent"))
                and entry.get("symplectic") in (None, True, False)):
            raise ReportError(f"{where}: manifest \"integrators\" entry {index + 1} is not {EXPECTED}")
        found.append(Integrator(entry["name"], entry.get("order"), entry.get("order_velocity_dependent"),
                                entry.get("symplectic")))
    return found


class Integrators:
    """Every integrator the folder's manifests list, each once, in the order the runs list them
    (tables taken by name, so the result never depends on which was read first)."""

    def __init__(self, listed=()):
        self._listed = {}
        for integrator in listed:
            self._listed.setdefault(integrator.name, integrator)
        self._position = {name: i for i, name in enumerate(self._listed)}

    @classmethod
    def from_results(cls, results):
        listed = []
        for name in sorted(results.tables):
            table = results.tables[name]
            listed += manifest_integrators(table.manifest, os.path.join(results.folder, table.filename))
        return cls(listed)

    @property
    def names(self):
        return list(self._listed)

    def get(self, name):
        return self._listed.get(name)

    def sort_key(self, name):
        """The runs' order for listed integrators, then any other method by name."""
        if name in self._position:
            return (0, self._position[name], "")
        return (1, 0, str(name))
