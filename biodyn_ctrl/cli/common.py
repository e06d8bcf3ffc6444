"""What the run functions of several commands share: the model the options choose, the signals, the output.

The options themselves are declared in :mod:`biodyn_ctrl.cli.options`; the helpers here turn
their parsed values into a model (:func:`load_model`), a choice of signals (:func:`chosen_signals`)
and written output (:func:`write_text`, :func:`write_json`, :func:`json_records`), the same way
in every command. ``options`` is a command's typed options (or any object with the attributes).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

from biodyn_ctrl.cli.options import MODEL_FILE, excluded_given
from biodyn_ctrl.errors import BiodynError

__all__ = [
    "chosen_signals",
    "named_or_file_model",
    "base_model",
    "chosen_damping",
    "load_model",
    "json_records",
    "write_text",
    "write_json",
]


def chosen_signals(options, default_outputs: list[str] | None = None) -> tuple[list[str], list[str] | None]:
    """The inputs and outputs the options of :func:`~biodyn_ctrl.cli.options.signal_options` ask for.

    Parameters
    ----------
    options
        Parsed options with ``excitation``, ``input`` and ``output``.
    default_outputs : list of str, optional
        Outputs without ``--output``; None leaves the choice to the library.

    Returns
    -------
    tuple
        ``(inputs, outputs)``: ``--input``, or without it F_feet for ``--excitation force``
        and a_base otherwise (base, the default excitation); ``--output`` or ``default_outputs``.

    Examples
    --------
    >>> from argparse import Namespace
    >>> chosen_signals(Namespace(excitation=None, input=None, output=None), ["a_head"])
    (['a_base'], ['a_head'])
    >>> chosen_signals(Namespace(excitation="force", input=None, output=None))
    (['F_feet'], None)
    """
    inputs = options.input or (["F_feet"] if options.excitation == "force" else ["a_base"])
    return inputs, options.output or (None if default_outputs is None else list(default_outputs))


def _is_model_file(text: str) -> bool:
    path = Path(text)
    return path.suffix.lower() in (".yaml", ".yml", ".json") or path.exists()


def named_or_file_model(text: str, subject_file: Path | None = None):
    """The model ``--model`` names, built for ``--subject`` if given: a body of the library, or a model file.

    Parameters
    ----------
    text : str
        A name of ``bd.model_library()`` (``thesis``, ``standing``, ``calibrated``, ``dri`` …) or
        the path of a ``.yaml``/``.yml``/``.json`` model file.
    subject_file : pathlib.Path, optional
        ``--subject``: the body of that name built for this subject
        (:func:`biodyn_ctrl.studies.library.published_model` with ``subject=``).

    Returns
    -------
    LumpedModel

    Raises
    ------
    BiodynError
        For an unknown name, a model file or a name a subject does not build (``thesis``,
        ``dri``) combined with a subject -- both before the subject file is read -- or an
        unreadable or invalid model or subject file (naming the file).

    Examples
    --------
    >>> named_or_file_model("calibrated_seated").metadata["posture"]
    'seated'
    >>> named_or_file_model("my_body.yaml", Path("me.yaml"))
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: --model = 'my_body.yaml': a model file is already built for its subject; give either --model FILE or --subject FILE (with --model calibrated, seated … to build a library body for it)
    """
    if _is_model_file(text):
        if subject_file is not None:
            raise BiodynError(
                "--model",
                text,
                "a model file is already built for its subject; give either --model FILE or --subject FILE "
                "(with --model calibrated, seated … to build a library body for it)",
            )
        from biodyn_ctrl.body.network import LumpedModel

        return LumpedModel.from_file(Path(text))
    from biodyn_ctrl.studies.library import check_subject_applies, published_model

    try:
        if subject_file is None:
            return published_model(text)
        check_subject_applies(text)
    except BiodynError as exc:
        if exc.field == "name":
            exc = BiodynError("--model", text, f"neither a model file (.yaml, .yml or .json) nor a name: {exc.reason}")
        else:
            exc = BiodynError("--model", text, f"{exc.reason}; or leave out --subject")
        raise exc from None
    from biodyn_ctrl.body.anthropometry import Subject

    return published_model(text, subject=Subject.from_file(subject_file))


def base_model(options):
    """The model of ``--thesis``, ``--model`` (built for ``--subject`` if given) or ``--subject`` (default: the preset), before ``--damping``."""
    if options.model is not None:
        other = excluded_given(options, MODEL_FILE)  # --thesis: see MODEL_FILE.excludes
        if other:
            raise BiodynError("--model", options.model, f"give either --model or {other}, not both")
        return named_or_file_model(options.model, options.subject)
    from biodyn_ctrl.body.standing import standing_model, thesis_model  # here: a model file needs none of it

    if options.thesis:
        return thesis_model()
    if options.subject is not None:
        from biodyn_ctrl.body.anthropometry import Subject

        return standing_model(Subject.from_file(options.subject))
    return standing_model()


def chosen_damping(options) -> dict | None:
    """``{"kind", "damping_ratio", "at_hz"}`` from ``--damping``, ``--damping-ratio``, ``--at-hz``; None without them.

    Raises
    ------
    BiodynError
        For ``--damping-ratio`` or ``--at-hz`` without ``--damping``.

    Examples
    --------
    >>> from argparse import Namespace
    >>> chosen_damping(Namespace(damping="modal", damping_ratio=[0.3], at_hz=None))
    {'kind': 'modal', 'damping_ratio': 0.3, 'at_hz': None}
    """
    kind, ratios, at_hz = options.damping, options.damping_ratio, options.at_hz
    if kind is None:
        for flag, value in (("--damping-ratio", ratios), ("--at-hz", at_hz)):
            if value is not None:
                raise BiodynError(flag, value, "say which damping with --damping modal|rayleigh|segment")
        return None
    ratio = ratios[0] if ratios is not None and len(ratios) == 1 else ratios
    return {"kind": kind, "damping_ratio": ratio, "at_hz": at_hz}


def load_model(options):
    """The model the options of :data:`~biodyn_ctrl.cli.options.MODEL_OPTIONS` select, with the damping asked for.

    ``--thesis``, ``--model NAME_OR_FILE`` or ``--subject FILE`` (default: the 50th-percentile
    preset), then ``--damping KIND --damping-ratio R … [--at-hz F1 F2]`` if given
    (:meth:`~biodyn_ctrl.LumpedModel.with_damping`).

    Parameters
    ----------
    options
        Parsed options with ``thesis``, ``subject`` (a path), ``model``, ``damping``,
        ``damping_ratio`` and ``at_hz``.

    Returns
    -------
    LumpedModel

    Raises
    ------
    BiodynError, OSError
        For an unreadable or invalid subject or model file, or bad damping options.

    Examples
    --------
    >>> from biodyn_ctrl.cli.modes import COMMAND
    >>> load_model(COMMAND.parse(["--thesis"])).n
    15
    >>> load_model(COMMAND.parse(["--damping", "modal", "--damping-ratio", "0.3"])).metadata["damping"]["kind"]
    'modal'
    """
    model = base_model(options)
    damping = chosen_damping(options)
    if damping is None:
        return model
    return model.with_damping(damping["kind"], damping_ratio=damping["damping_ratio"], at_hz=damping["at_hz"])


def json_records(frame) -> list[dict]:
    """The rows of a table as JSON-safe dicts: missing and non-finite values become None.

    Parameters
    ----------
    frame : pandas.DataFrame
        Any table; numpy scalars become Python numbers.

    Returns
    -------
    list of dict
        One dict per row, column name to value, ready for :func:`write_json`.

    Examples
    --------
    >>> import pandas as pd
    >>> json_records(pd.DataFrame({"f (Hz)": [1.5, float("nan")], "zeta": [float("inf"), 0.1], "n": [1, 2]}))
    [{'f (Hz)': 1.5, 'zeta': None, 'n': 1}, {'f (Hz)': None, 'zeta': 0.1, 'n': 2}]
    """
    records = []
    for row in frame.astype(object).where(frame.notna(), None).to_dict(orient="records"):
        clean = {}
        for key, value in row.items():
            if hasattr(value, "item"):
                value = value.item()
            if isinstance(value, float) and not math.isfinite(value):
                value = None
            clean[key] = value
        records.append(clean)
    return records


def write_text(text: str, out: Path | None, *, announce: bool = False) -> None:
    """Write ``text`` to the file ``out`` (UTF-8) or, without one, to stdout.

    Parameters
    ----------
    text : str
        Written as is (end it with a newline).
    out : pathlib.Path or None
        The ``--out`` file; None for stdout.
    announce : bool, optional
        After writing a file, print "wrote FILE" on stdout.

    Examples
    --------
    >>> write_text("a b\\n", None)
    a b
    """
    if out is None:
        sys.stdout.write(text)
        return
    Path(out).write_text(text, encoding="utf-8")
    if announce:
        print(f"wrote {out}")


def write_json(data: object, out: Path | None, *, announce: bool = False) -> None:
    """Write ``data`` as indented JSON (no NaN) to ``out`` or to stdout, as :func:`write_text`.

    Parameters
    ----------
    data : object
        JSON-serialisable (finite floats only).
    out : pathlib.Path or None
        The ``--out`` file; None for stdout.
    announce : bool, optional
        After writing a file, print "wrote FILE" on stdout.

    Raises
    ------
    ValueError
        For NaN or infinite floats in ``data``.

    Examples
    --------
    >>> write_json({"f (Hz)": [0.5, 40]}, None)
    {
      "f (Hz)": [
        0.5,
        40
      ]
    }
    """
    write_text(json.dumps(data, indent=2, allow_nan=False) + "\n", out, announce=announce)
