"""population(model=...): every named body's rows equal that body built one by one; a callable; on Dask; bad input."""

import time

import numpy as np
import pandas as pd
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, Subject, population, population_summary
from biodyn_ctrl.body.seated import seated_model
from biodyn_ctrl.body.stacks.seated_stacks import seated_stack
from biodyn_ctrl.body.stacks.subject_batches import SubjectBatch
from biodyn_ctrl.body.standing import DOFS
from biodyn_ctrl.dynamics.modes.modal import damped_modes
from biodyn_ctrl.studies.calibration import calibrated_model
from biodyn_ctrl.studies.populations import FEATURE_COLUMNS

BUILDERS = {
    "standing": bd.standing_model,
    "thesis": bd.standing_model,
    "calibrated": calibrated_model,
    "seated": seated_model,
    "calibrated_seated": lambda subject: calibrated_model(subject, posture="seated"),
}
FREQUENCIES = [f"natural frequency {r} (Hz)" for r in range(1, 16)]
RATIOS = [f"damping ratio {r}" for r in range(1, 16)]


def _check_row(table, row, model):
    """The row's frequencies, damping ratios and peaks are those of ``model`` (built one by one)."""
    values = table.iloc[row]
    np.testing.assert_allclose(values[FREQUENCIES].to_numpy(float), bd.natural_frequencies(model), rtol=1e-9)
    modes = damped_modes(model)
    ratios = values[RATIOS].to_numpy(float)
    oscillatory = modes.damping_ratios[np.array(modes.kinds) == "oscillatory"]
    np.testing.assert_allclose(ratios[: len(oscillatory)], oscillatory, rtol=1e-8)
    assert np.isnan(ratios[len(oscillatory) :]).all()
    assert values["overdamped poles"] == 2 * (15 - len(oscillatory))
    for peak, frequency, response in (
        ("apparent mass peak (kg)", "apparent mass peak frequency (Hz)", lambda f: bd.apparent_mass(model, f)),
        (
            "head transmissibility peak (1)",
            "head transmissibility peak frequency (Hz)",
            lambda f: bd.transmissibility(model, f, to="head"),
        ),
    ):
        f = values[frequency]
        grid = np.linspace(f * (1 - 1e-2), f * (1 + 1e-2), 4001)
        amplitude = response(grid)
        curve = amplitude.amplitude(amplitude.outputs[0])
        # the value at the stated frequency is the stated peak, and nothing near it is higher
        at = response([f])
        assert at.amplitude(at.outputs[0])[0] == pytest.approx(values[peak], rel=1e-9)
        assert curve.max() <= values[peak] * (1 + 1e-9)


@pytest.mark.parametrize("name", list(BUILDERS))
def test_named_body_rows_equal_bodies_built_one_by_one(name):
    table = population(9, seed=31, chunk_size=4, model=name)
    assert table.attrs["model"] == name and (table["model"] == name).all()
    for row in (0, 4, 8):
        subject = SubjectBatch.from_frame(table.iloc[[row]]).subject(0)
        _check_row(table, row, BUILDERS[name](subject))


def test_the_bodies_differ_as_they_should():
    """Calibrated bodies are damped (peaks near 5 Hz, heights of a body's mass); the thesis's equations are not."""
    tables = {name: population(30, seed=2, model=name) for name in BUILDERS}
    pd.testing.assert_frame_equal(
        tables["thesis"].drop(columns="model"), tables["standing"].drop(columns="model"), check_exact=True
    )
    for name in ("calibrated", "calibrated_seated"):
        peak = tables[name]["apparent mass peak (kg)"] / tables[name]["body_mass (kg)"]
        assert peak.between(1.0, 3.0).all()  # damped: the peak is a few times the static mass
        assert tables[name]["apparent mass peak frequency (Hz)"].between(3.0, 7.0).all()
    assert (tables["standing"]["apparent mass peak (kg)"] / tables["standing"]["body_mass (kg)"] > 50).all()
    # the same subjects in every table (the body does not change the draw)
    for name in BUILDERS:
        np.testing.assert_array_equal(tables[name]["body_mass (kg)"], tables["standing"]["body_mass (kg)"])


def test_seated_stack_equals_seated_models_with_drawn_parameters():
    subjects = [Subject.us_male_50th(), Subject.us_male_50th().scaled(stature=1.8, body_mass=85.0)]
    modulus = np.array([1.1e6, 1.6e6])
    stack = seated_stack(SubjectBatch.from_subjects(subjects), bd.SegmentParameters(elastic_modulus=modulus))
    for row, subject in enumerate(subjects):
        model = seated_model(subject, elastic_modulus=float(modulus[row]))
        assert model.dofs == DOFS
        np.testing.assert_allclose(stack.masses[row], model.masses, rtol=1e-14)
        np.testing.assert_allclose(stack.K[row], model.K, rtol=1e-13, atol=1e-9)
        np.testing.assert_allclose(stack.C[row], model.C, rtol=1e-13, atol=1e-12)
    table = population(subjects=subjects, model="seated", elastic_modulus=1.6e6)
    np.testing.assert_allclose(
        table.loc[1, FREQUENCIES].to_numpy(float),
        bd.natural_frequencies(seated_model(subjects[1], elastic_modulus=1.6e6)),
        rtol=1e-9,
    )


def test_a_callable_runs_per_subject_and_may_break_the_mirror():
    calls = []

    def lopsided(subject):  # a stiffer right knee: no left/right symmetry, so no mirror split
        calls.append(subject)
        body = bd.standing_model(subject)
        springs = [(e.node_a, e.node_b, e.value * (1.5 if e.label == "K11" else 1.0), e.label) for e in body.springs]
        return body.replaced(springs=springs)

    table = population(5, seed=4, chunk_size=2, model=lopsided)
    assert len(calls) == 5 + 1  # every subject, and the reference once before the work
    assert table.attrs["model"].endswith("lopsided") and table.attrs["model"].startswith("build: ")
    for row in (0, 4):
        _check_row(table, row, lopsided(SubjectBatch.from_frame(table.iloc[[row]]).subject(0)))
    same = population(5, seed=4, chunk_size=2, model=calibrated_model)
    named = population(5, seed=4, chunk_size=2, model="calibrated")
    pd.testing.assert_frame_equal(
        same.drop(columns="model"), named.drop(columns="model"), check_exact=False, rtol=1e-9, atol=1e-12
    )


def test_summary_plot_and_parquet_say_which_body(tmp_path):
    table = population(12, seed=5, model="calibrated_seated")
    summary = population_summary(table)
    assert summary.attrs["model"] == "calibrated_seated" and "model" not in summary.index
    fig = bd.plot_population(table)
    assert "calibrated_seated" in fig._suptitle.get_text()
    table.to_parquet(tmp_path / "t.parquet")
    back = pd.read_parquet(tmp_path / "t.parquet")
    assert back.attrs["model"] == "calibrated_seated" and (back["model"] == "calibrated_seated").all()
    table.to_csv(tmp_path / "t.csv")
    assert population_summary(pd.read_csv(tmp_path / "t.csv")).attrs["model"] == "calibrated_seated"


def test_calibrated_population_on_a_dask_local_cluster_is_the_same_table():
    import distributed

    local = population(24, seed=9, chunk_size=10, model="calibrated")
    with (
        distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = population(24, seed=9, chunk_size=10, model="calibrated", scheduler=client)
        seated = population(8, seed=9, chunk_size=4, model="seated", scheduler=client)
    pd.testing.assert_frame_equal(local, remote, check_exact=True)
    pd.testing.assert_frame_equal(seated, population(8, seed=9, chunk_size=4, model="seated"), check_exact=True)
    assert remote.attrs["model"] == "calibrated"


def _raises(subject):
    raise RuntimeError("no such subject")


def _not_a_model(subject):
    return "a body"


def _breaks_later(subject):
    if subject.body_mass > 0 and abs(subject.body_mass - Subject.us_male_50th().body_mass) > 1e-9:
        raise ValueError("too heavy")
    return bd.standing_model(subject)


def _three_dofs(subject):
    return bd.published_model("dri")


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"model": "calibrate"}, r"model = 'calibrate': unknown body; did you mean 'calibrated'\? use one of \["),
        ({"model": "lying"}, r"'standing', 'thesis', 'calibrated', 'seated', 'calibrated_seated'"),
        ({"model": 3}, "unknown body"),
        ({"model": "calibrated", "clearance": 0.04}, r"clearance = 0.04: does not apply to model 'calibrated'"),
        ({"model": "calibrated_seated", "stiffness_rule": "table_4_5"}, "does not apply"),
        ({"model": "seated", "stiffness_rule": "table_4_5"}, "the seated one has its own"),
        ({"model": _raises}, r"model \(subject reference of the distribution\) = '_raises': raised RuntimeError"),
        ({"model": _not_a_model}, "must return a LumpedModel"),
        ({"model": _three_dofs}, "needs the 15 dofs"),
        ({"model": _raises, "elastic_modulus": 1e6}, "does not apply to model 'build: "),
    ],
)
def test_bad_model_is_refused_before_any_work(kwargs, message):
    start = time.perf_counter()
    with pytest.raises(BiodynError, match=message):
        population(10**9, **kwargs)
    assert time.perf_counter() - start < 5.0


def test_a_build_failing_for_one_subject_names_its_row():
    subjects = [Subject.us_male_50th(), Subject.us_male_50th(), Subject.us_male_50th().scaled(body_mass=90.0)]
    with pytest.raises(BiodynError, match=r"model \(subject 2\) = '_breaks_later': raised ValueError: too heavy"):
        population(subjects=subjects, model=_breaks_later, chunk_size=2)
    assert set(FEATURE_COLUMNS) <= set(population(subjects=subjects[:2], model=_breaks_later))
