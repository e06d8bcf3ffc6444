"""A library of published lumped models of the human body, each with its source.

Every model is a model file in ``biodyn_ctrl/data/models/`` (the format of
:mod:`biodyn_ctrl.body.model_files`), except the thesis's two, which are built by
:func:`~biodyn_ctrl.body.standing.thesis_model` and
:func:`~biodyn_ctrl.body.standing.standing_model`. A model enters only with values read
in a source (its ``source`` and ``metadata["read_at"]``) and with the numbers that source
states the model gives (``metadata["checks"]``), which the tests reproduce by computing them
from the model. ``docs/models.md`` says which model is for what, and which published
models were looked for and left out, and why.

=====================  ========  =====  =====================================================
name                   posture   dofs   what it is
=====================  ========  =====  =====================================================
``thesis``             standing  15     the thesis's model as published (Tables 4.4, 4.5, 5.6)
``standing``           standing  15     the thesis's model computed from Table 4.1 (default subject)
``calibrated``         standing  15     ``standing`` with dashpots by tissue group, its peak at 5.5 Hz
``seated``             seated    15     the thesis's segments sitting (:func:`~biodyn_ctrl.seated_model`)
``calibrated_seated``  seated    15     ``seated`` fitted to ISO 5982 and Fairley & Griffin
``dri``                seated    1      Dynamic Response Index spine model (ejection seats), per kg
``giacomin_2007_...``  seated    1      Giacomin's allometric model (``body_mass=`` in kg)
=====================  ========  =====  =====================================================

A one-dof model file whose ``metadata["regression"]`` gives ``m1_kg``, ``k1_N_per_m`` and
``c1_N_s_per_m`` as functions of the body mass M (``{coefficient, exponent}`` each,
``value = coefficient · M^exponent``) is rebuilt for another mass by
``published_model(name, body_mass=M)`` within ``metadata["regression_mass_range_kg"]``; the mass
its one dof does not carry rides on the seat (``base_mass``).

Each call returns a new model, so a caller may change it freely.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import pandas as pd

from biodyn_ctrl.body.network import LumpedModel
from biodyn_ctrl.body.seated import seated_model
from biodyn_ctrl.body.standing import THESIS_CITATION, standing_model, thesis_model
from biodyn_ctrl.errors import BiodynError, did_you_mean
from biodyn_ctrl.studies.calibration import calibrated_model, calibration_read_at
from biodyn_ctrl.studies.model_names import MODELS_DIR, SUBJECT_BODIES, model_names
from biodyn_ctrl.validation import finite_number

__all__ = [
    "MODELS_DIR",
    "THESIS_CITATION",
    "LIBRARY_COLUMNS",
    "model_library",
    "published_model",
    "check_subject_applies",
    "model_path",
]

#: The columns of :func:`model_library`, in order.
LIBRARY_COLUMNS = (
    "name",
    "posture",
    "degrees of freedom",
    "direction",
    "description",
    "citation",
    "validated against",
    "checks",
    "read at",
)

_DIRECTION = "vertical (z); force inputs at the feet and hands, or a platform under the feet"
_SEATED_DIRECTION = "vertical (z); a rigid seat and footrest moving together (a_base), or force inputs"

#: The thesis's two models: how each is built and what the library says of it.
_BUILT = {
    "thesis": {
        "build": thesis_model,
        "description": "the thesis's 15-mass standing model as published: masses of Table 4.4, springs of "
        "Table 4.5 (K16 = K15), dampers of Table 5.6",
        "validated_against": "the resonances Garg and Ross (1976) measured on standing subjects (2, 6 and 20 Hz "
        "in head transmissibility), as the thesis states; its own tables do not follow from "
        "its matrices (docs/reproduction.md)",
        "checks": "Tables 4.4, 4.5, 5.6 and 6.2 (docs/reproduction.md)",
    },
    "standing": {
        "build": standing_model,
        "description": "the thesis's 15-mass standing model computed from the 31 measurements of Table 4.1 "
        "(50th-percentile US male, 68.44 kg) through its equations 4.2-5.2",
        "validated_against": "as the thesis model; its fundamental is 2.09 Hz with a damping ratio near 0.001, "
        "well below measured standing bodies",
        "checks": "Tables 4.4-6.3 recomputed (docs/reproduction.md)",
    },
    "calibrated": {
        "build": calibrated_model,
        "description": "the thesis's 15-mass standing model (masses and topology of standing_model()) with a "
        "dashpot beside every spring (one damping ratio per tissue group, carried over from the "
        "calibrated seated body) and its moduli multiplied by one factor so that the apparent mass "
        "peaks at 5.5 Hz, the centre of the 5-6 Hz stated for standing people "
        "(data/calibrated_standing.yaml, docs/measurements.md)",
        "validated_against": "the one stated number it is calibrated to (Matsumoto & Griffin 2002: 5-6 Hz); "
        "nothing else: the height of its peak, its damping, its transmissibilities and its "
        "response above 10 Hz are not calibrated",
        "checks": "apparent-mass peak 5.5 Hz (inside 5-6 Hz); the fit reproduced from its stored set-up "
        "(tests/studies/test_calibration.py)",
        "read_at": calibration_read_at,
    },
    "seated": {
        "build": seated_model,
        "posture": "seated",
        "description": "the thesis's 15 segments (Table 4.1, 50th-percentile US male, 68.44 kg) in the sitting "
        "posture: pelvis and thighs on a rigid seat through the buttock and thigh tissue (the new "
        "seat-contact stiffness, eq. 4.6), the spine and torso above, the arms hanging, the lower "
        "legs and feet on a footrest moving with the seat; the thesis's eq. 5.1 dashpots",
        "validated_against": "nothing: as the thesis's standing model, nearly undamped (eq. 5.1 dashpots)",
        "checks": "static apparent mass equals the total mass; the unchanged springs equal the standing "
        "body's (tests/body/test_seated.py)",
    },
    "calibrated_seated": {
        "build": lambda subject=None: calibrated_model(subject, posture="seated"),
        "posture": "seated",
        "description": "the seated body with a dashpot beside every spring, its moduli and two tissue damping "
        "ratios fitted jointly to the ISO 5982:2001 mean seat-to-head transmissibility and the "
        "normalised seat apparent mass of Fairley & Griffin 1989 (data/calibrated_seated.yaml)",
        "validated_against": "the two curves it is fitted to (0.5-20 Hz, magnitude and phase); no backrest, "
        "feet on a footrest moving with the seat",
        "checks": "seat-to-head transmissibility within 0.05 of the ISO 5982 mean over 0.5-20 Hz; the fit "
        "reproduced from its stored set-up (tests/studies/test_seated_calibration.py)",
        "read_at": lambda: calibration_read_at("seated"),
    },
}


def _models_dir() -> Path:
    return Path(str(resources.files("biodyn_ctrl").joinpath(MODELS_DIR)))


def _names() -> list[str]:
    return list(model_names())


def model_path(name: str) -> Path:
    """The model file of a library model that has one (every model but ``thesis`` and ``standing``).

    Raises
    ------
    BiodynError
        For an unknown name, or for ``thesis``/``standing`` (built by functions, not files).

    Examples
    --------
    >>> model_path("dri").name
    'dri.yaml'
    """
    _check_name(name)
    if name in _BUILT:
        raise BiodynError("name", name, "is built by a function, not read from a file; use published_model(name)")
    return _models_dir() / f"{name}.yaml"


def _check_name(name: object) -> None:
    if not isinstance(name, str) or name not in _names():
        raise BiodynError(
            "name", name, f"unknown published model; {did_you_mean(name, _names())}the models are {_names()}"
        )


def published_model(name: str, *, body_mass: float | None = None, subject=None) -> LumpedModel:
    """A model of the library, with its citation in ``.source``.

    Parameters
    ----------
    name : str
        A name of :func:`model_library` (``"thesis"``, ``"standing"``, ``"dri"``, ...).
    body_mass : float, optional
        The total body mass in kg of a model whose file gives its values as regressions on it
        (``giacomin_2007_allometric``); default the file's own.
    subject : Subject, optional
        The person to build the body for: the 15-segment bodies of
        :data:`~biodyn_ctrl.studies.model_names.SUBJECT_BODIES` are built from its measurements
        (``published_model("calibrated", subject=s)`` is ``calibrated_model(s)``), and a model
        whose file regresses on the body mass takes the subject's ``body_mass``. The thesis's
        published body and a model with no regression (``dri``, per kg) are refused
        (:func:`check_subject_applies`). Default: the preset (68.44 kg).

    Returns
    -------
    LumpedModel
        A new model each call. ``.source`` holds the full citation, ``.description`` what it
        is, ``.metadata`` posture, direction, degrees of freedom, what the source validated
        it against, the numbers the source states it gives (``checks``) and where they were
        read (``read_at``). ``thesis`` and ``standing`` are
        :class:`~biodyn_ctrl.body.standing.StandingModel` objects.

    Raises
    ------
    BiodynError
        For an unknown name (the message lists the names), or a body mass for a model without
        regressions or outside their range.

    Examples
    --------
    >>> dri = published_model("dri")
    >>> dri.dofs, dri.metadata["posture"]
    (('spine',), 'seated')
    >>> "Dynamic Response Index" in dri.source
    True
    >>> published_model("thesis").source.startswith("Evaluation of damping coefficients")
    True
    >>> from biodyn_ctrl import Subject
    >>> heavy = Subject.us_male_50th().replace(body_mass=80.0)
    >>> round(float(published_model("calibrated", subject=heavy).M.sum()), 2)
    80.0
    >>> round(published_model("giacomin_2007_allometric", subject=heavy).metadata["body_mass_kg"], 2)
    80.0
    """
    if subject is not None:
        check_subject_applies(name)
        if body_mass is not None:
            raise BiodynError("body_mass", body_mass, "give either a subject or a body mass, not both")
        if name not in _BUILT:
            return published_model(name, body_mass=subject.body_mass)
    _check_name(name)
    if name in _BUILT:
        if body_mass is not None:
            raise BiodynError("body_mass", body_mass, f"{name!r} is built from a subject; give it a Subject instead")
        entry = _BUILT[name]
        model = entry["build"]() if subject is None else entry["build"](subject)
        if not name.startswith("calibrated"):  # the calibrated models cite their targets' sources too
            model.source = THESIS_CITATION
        model.description = entry["description"]
        posture = entry.get("posture", "standing")
        model.metadata = {
            **model.metadata,  # its damping, its calibration record, the seated body's supports
            "posture": posture,
            "direction": _SEATED_DIRECTION if posture == "seated" else _DIRECTION,
            "degrees_of_freedom": model.n,
            "validated_against": entry["validated_against"],
            "checks": entry["checks"],
            "read_at": entry["read_at"]() if "read_at" in entry else ["the thesis (the seed text of this project)"],
        }
        return model
    model = LumpedModel.from_file(model_path(name))
    return model if body_mass is None else _for_body_mass(model, body_mass)


def check_subject_applies(name: str) -> None:
    """Refuse a library model that a subject does not build, before the subject is read.

    A subject builds the 15-segment bodies (:data:`~biodyn_ctrl.studies.model_names.SUBJECT_BODIES`)
    and sets the body mass of a model whose file regresses on it. The thesis's body is its
    published tables (``standing`` is its equations for a subject) and a model without a
    regression (``dri``, per kg of moving mass) does not depend on who sits on it.

    Raises
    ------
    BiodynError
        For an unknown name or a model a subject does not build, saying which ones it does.

    Examples
    --------
    >>> check_subject_applies("calibrated_seated")
    >>> check_subject_applies("thesis")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: model = 'thesis': is the thesis's published body (its Tables 4.4-5.6), not built from a subject; for a subject use standing (the thesis's equations) or calibrated
    """
    _check_name(name)
    if name in SUBJECT_BODIES:
        return
    built_for_subject = ", ".join(SUBJECT_BODIES)
    if name == "thesis":
        reason = (
            "is the thesis's published body (its Tables 4.4-5.6), not built from a subject; "
            "for a subject use standing (the thesis's equations) or calibrated"
        )
    elif name in _BUILT or not LumpedModel.from_file(model_path(name)).metadata.get("regression"):
        reason = f"does not depend on a subject; a subject builds {built_for_subject}"
    else:
        return
    raise BiodynError("model", name, reason)


def _for_body_mass(template: LumpedModel, body_mass) -> LumpedModel:
    """A one-dof regression model rebuilt for a total body mass in kg (the module notes)."""
    meta = template.metadata
    regression = meta.get("regression")
    if not regression or template.n != 1:
        raise BiodynError("body_mass", body_mass, f"model {template.name!r} has no regression on the body mass")
    low, high = meta["regression_mass_range_kg"]
    mass = finite_number("body_mass", body_mass, "kg")
    if not low <= mass <= high:
        raise BiodynError("body_mass", body_mass, f"outside {low:g}-{high:g} kg, the range the regressions span")
    value = {key: spec["coefficient"] * mass ** spec["exponent"] for key, spec in regression.items()}
    dof = template.dofs[0]
    spring, damper = template.springs[0], template.dampers[0]
    return template.replaced(
        masses={dof: value["m1_kg"]},
        springs=[(dof, "ground", value["k1_N_per_m"], spring.label)],
        dampers=[(dof, "ground", value["c1_N_s_per_m"], damper.label)],
        base_mass=mass - value["m1_kg"],
        metadata={**meta, "body_mass_kg": mass},
    )


def _checks_text(checks) -> str:
    if isinstance(checks, str):
        return checks
    return "; ".join(
        f"{c['quantity']} = {c['value']:g}" + ("" if c["unit"] == "1" else f" {c['unit']}") for c in checks
    )


def model_library() -> pd.DataFrame:
    """Every model the package ships, one row each, with its citation.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`LIBRARY_COLUMNS`: ``name`` (for :func:`published_model`),
        ``posture``, ``degrees of freedom``, excitation ``direction``, ``description``,
        the full ``citation``, what the source ``validated against``, the ``checks`` (the
        numbers the source states the model gives, which the tests reproduce) and where the
        values were ``read at``.

    Examples
    --------
    >>> table = model_library()
    >>> table["name"].tolist()[:2]
    ['thesis', 'standing']
    >>> int(table.set_index("name").loc["dri", "degrees of freedom"])
    1
    """
    rows = []
    for name in _names():
        model = published_model(name)
        meta = model.metadata
        rows.append(
            {
                "name": name,
                "posture": meta["posture"],
                "degrees of freedom": model.n,
                "direction": meta["direction"],
                "description": model.description,
                "citation": model.source,
                "validated against": meta["validated_against"],
                "checks": _checks_text(meta["checks"]),
                "read at": "; ".join(meta["read_at"]),
            }
        )
    return pd.DataFrame(rows, columns=list(LIBRARY_COLUMNS))
