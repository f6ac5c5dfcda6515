"""Per-worker outcomes against the run's tables: the type-7 percentiles (numpy.percentile's default
"linear" method is Hyndman & Fan's type 7, the tables' quantile) of the endurance and reduction columns
are the table's, the exhausted flags count its workers not sustaining the task, and the arrays are
read-only views of the engine's own columns."""

import numpy
import pytest

PERCENTILES = [1, 5, 10, 25, 50, 75, 90, 95, 99]  # engine::kReportPercentiles, in percent


def type7(values, p):
    """x[lo] + (h − lo)(x[lo+1] − x[lo]), h = (n − 1)p: the engine's own arithmetic, for equality to the bit."""
    x = numpy.sort(values)
    h = (len(x) - 1) * p
    lo = int(numpy.floor(h))
    hi = min(lo + 1, len(x) - 1)
    return x[lo] if x[hi] == x[lo] else x[lo] + (h - numpy.floor(h)) * (x[hi] - x[lo])


@pytest.mark.parametrize("study", ["drilling", "drilling_work_rest"])
def test_worker_columns_give_the_tables_percentiles(ergopop, study):
    result = ergopop.run(study, workers=3001, seed=17, per_worker=True)
    w = result.workers
    n = 3001
    assert w["stature_m"].shape == (n,) and w["endurance_s"].shape == (len(w["joints"]), n)
    finite_checked = 0
    for j, label in enumerate(w["joints"]):
        joint = result["population"][label]
        met = w["endurance_s"][j]
        # A load history's endurance is +inf for a worker never exhausted: "not_exhausted" in the JSON.
        table = [joint["met_s"][f"p{p}"] for p in PERCENTILES]
        table = [numpy.inf if value == "not_exhausted" else value for value in table]
        assert [type7(met, p / 100) for p in PERCENTILES] == table
        finite = [k for k, value in enumerate(table) if numpy.isfinite(value)]
        finite_checked += len(finite)
        if finite:
            numpy_type7 = numpy.percentile(met, [PERCENTILES[k] for k in finite])
            assert numpy_type7 == pytest.approx([table[k] for k in finite], rel=1e-12)
        reduction = w["reduction_at_end"][j]
        sustaining = reduction[~numpy.isnan(reduction)]
        assert [type7(sustaining, p / 100) for p in PERCENTILES] == [
            joint["reduction_at_end"][f"p{p}"] for p in PERCENTILES
        ]
        assert int(w["exhausted"][j].sum()) == joint["not_sustaining"]
        assert numpy.array_equal(w["exhausted"][j] == 1, numpy.isnan(reduction))
    # drilling_work_rest: the shoulder's p1, p5 and p10 are within the horizon, the elbow never exhausts.
    assert finite_checked >= 3


def test_arrays_are_read_only_views_that_outlive_the_result(ergopop):
    w = ergopop.worker_outcomes("drilling", workers=1000)
    stature = w["stature_m"]
    del w
    assert not stature.flags.writeable and not stature.flags.owndata
    with pytest.raises(ValueError):
        stature[0] = 2.0
    assert 1.4 < stature.mean() < 2.0  # still the engine's values once the dict is gone


def test_a_mixed_workforce_has_its_sexes_and_bodies(ergopop):
    """drilling_mixed_workforce: 30 % women, bodies from 3DSSPP's 2016 set, where women are shorter."""
    n = 20000
    w = ergopop.worker_outcomes("drilling_mixed_workforce", workers=n)
    women = w["female"] == 1
    assert abs(women.mean() - 0.3) < 4 * (0.3 * 0.7 / n) ** 0.5  # binomial, four standard errors
    assert w["stature_m"][women].mean() < w["stature_m"][~women].mean() - 0.08
    assert numpy.all(w["age_years"] == 0.0)  # no strength of the study depends on age: not drawn


def test_a_task_of_phases_is_refused_for_now(ergopop):
    with pytest.raises(ValueError, match="held posture only"):
        ergopop.worker_outcomes("drilling_shift", workers=10)


def test_a_table_beyond_the_limit_is_refused(ergopop):
    with pytest.raises(ergopop.StudyError, match="expected at most"):
        ergopop.worker_outcomes("drilling", workers=ergopop._ergopop.worker_table_value_limit)
