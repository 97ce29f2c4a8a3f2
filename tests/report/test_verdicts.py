"""The verdicts of the at-a-glance matrix come from the tables' codes (verdict_code, adequacy_code,
class, status_code, expected_class), never from their sentences; a table without the codes (an older
odeval) gives "—" and a note naming it."""

import os

from odeval_report import cli as report_cli
from odeval_report.integrators import Integrators
from odeval_report.tables import Results, Table
from odeval_report.verdicts import drift_verdict, order_verdict, stability_verdict, verdict_matrix

from test_report import rewrite, write_synthetic_results


def table(name, rows):
    columns = list(rows[0]) if rows else []
    return Table(name=name, title=name, columns=columns, rows=rows, notes=[], manifest={}, filename=name + ".json")


def fit(code, verdict="as theory at dt = 0.1", order=2.0, adequacy="adequate"):
    return {"problem": "spring", "integrator": "velocity-verlet", "order": order, "expected_order": 2,
            "verdict": verdict, "adequacy": "adequate: every error is above", "verdict_code": code,
            "adequacy_code": adequacy}


def test_the_code_decides_not_the_sentence():
    assert order_verdict(fit("differs", verdict="as theory")).tone == "bad"
    assert order_verdict(fit("as_theory", verdict="DIFFERS from theory")).tone == "good"
    assert order_verdict(fit("exact_to_rounding", order=None)).tone == "good"
    for code in ("below_reference", "no_asymptotic_range", "not_measured"):
        assert order_verdict(fit(code)).tone == "neutral"
    assert order_verdict(fit("unknown_code")).tone == "absent"


def test_an_inadequate_reference_is_said_beside_the_order():
    verdict = order_verdict(fit("as_theory", adequacy="inadequate"))
    assert verdict.tone == "good" and "reference inadequate" in verdict.detail and "⚠" in verdict.short


def drift_row(cls, status="ok", expected="bounded"):
    return {"problem": "kepler-circular", "integrator": "rk4", "dt": 0.01, "class": cls, "status_code": status,
            "expected_class": expected, "status": "ok, every step finite"}


def test_drift_class_against_the_expected_class():
    assert drift_verdict(drift_row("bounded")).tone == "good"
    assert drift_verdict(drift_row("secular")).tone == "bad"
    assert drift_verdict(drift_row("secular", expected="")).tone == "neutral"
    assert drift_verdict(drift_row("exponential", expected="")).tone == "bad"
    assert drift_verdict(drift_row("bounded", status="failed")).tone == "bad"
    assert drift_verdict(drift_row("bounded", status="diverged")).text == "run diverged"


def stability_row(code, measured=1.98, theory=2.0):
    return {"problem": "spring", "integrator": "symplectic-euler", "largest_stable_dt": measured,
            "theoretical_dt": theory, "verdict_code": code, "stable_at_frame_time": None}


def test_stability_codes():
    assert stability_verdict(stability_row("as_theory")).tone == "good"
    assert stability_verdict(stability_row("below_theory")).tone == "bad"
    assert stability_verdict(stability_row("unstable", measured="none")).tone == "bad"
    assert stability_verdict(stability_row("no_theory", theory=None)).tone == "neutral"
    found = stability_verdict(stability_row("no_limit_found", measured=1000.0, theory=None))
    assert found.tone == "good" and "1000" in found.detail and "search" in found.detail


def test_matrix_takes_drift_at_the_common_dt_and_lists_every_problem():
    results = Results(folder="unused")
    results.tables["convergence_fits"] = table("convergence_fits", [fit("as_theory")])
    rows = [dict(drift_row("bounded"), dt=0.01), dict(drift_row("exponential", expected=""), dt=0.5,
                                                      integrator="explicit-euler"),
            dict(drift_row("bounded"), dt=0.01, integrator="explicit-euler")]
    results.tables["drift"] = table("drift", rows)
    results.tables["stability"] = table("stability", [stability_row("as_theory")])
    matrix = verdict_matrix(results, Integrators())
    assert sorted(matrix) == ["kepler-circular", "spring"]
    assert matrix["kepler-circular"]["explicit-euler"].drift.tone == "good"  # dt 0.01, run by both
    assert matrix["spring"]["velocity-verlet"].order.tone == "good"
    assert matrix["spring"]["symplectic-euler"].stability.tone == "good"


def test_the_matrix_judges_the_double_case_when_a_float_one_ran_beside_it():
    results = Results(folder="unused")
    results.tables["convergence_fits"] = table("convergence_fits", [dict(fit("as_theory"), precision="double"),
                                                                    dict(fit("differs"), precision="float")])
    matrix = verdict_matrix(results, Integrators())
    assert matrix["spring"]["velocity-verlet"].order.tone == "good"


def test_a_table_without_codes_is_named_and_shows_a_dash(tmp_path):
    folder = write_synthetic_results(str(tmp_path / "results"))

    def drop(*columns):
        def change(document):
            for column in columns:
                document["columns"].remove(column)
                for row in document["rows"]:
                    del row[column]
        return change
    rewrite(folder, "convergence_fits", drop("verdict_code", "adequacy_code"))
    rewrite(folder, "stability", drop("verdict_code"))
    assert report_cli.main([folder]) == 0
    with open(os.path.join(folder, "report", "index.html"), encoding="utf-8") as f:
        page = f.read()
    glance = page[page.index('<section id="glance">'):page.index('<section id="problem-')]
    assert "he table <code>convergence_fits</code> is from an older odeval" in glance
    assert "the table <code>stability</code> is from an older odeval" in glance
    assert "✓ p " not in glance and "✗ p " not in glance  # no order verdict made up from the sentences
    assert 'class="absent" href="#order-spring-rk4"' in glance
