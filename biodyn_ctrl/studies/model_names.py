"""The names of the model library, and which of them a subject builds, without importing NumPy.

:func:`biodyn_ctrl.studies.library.published_model` builds the models these names name; the
command line lists them in ``--help`` from here (``--help`` imports no heavy library). The
built names are the thesis's bodies; the others are the stems of the model files in
``biodyn_ctrl/data/models/``.

Examples
--------
>>> model_names()[:3]
('thesis', 'standing', 'calibrated')
>>> "dri" in model_names(), "thesis" in SUBJECT_BODIES
(True, False)
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

__all__ = ["MODELS_DIR", "SUBJECT_BODIES", "BUILT_NAMES", "file_model_names", "model_names"]

#: Where the model files live, relative to the package.
MODELS_DIR = "data/models"

#: The 15-segment bodies built from a subject's measurements (``published_model(name, subject=...)``).
SUBJECT_BODIES = ("standing", "calibrated", "seated", "calibrated_seated")

#: The models built by functions rather than read from files: the thesis's published body
#: (its tables, not built from a subject) and the bodies of :data:`SUBJECT_BODIES`.
BUILT_NAMES = ("thesis", *SUBJECT_BODIES)


@lru_cache(maxsize=1)
def file_model_names() -> tuple[str, ...]:
    """The names of the library's model files (their stems), sorted."""
    folder = resources.files("biodyn_ctrl").joinpath(MODELS_DIR)
    return tuple(sorted(entry.name[: -len(".yaml")] for entry in folder.iterdir() if entry.name.endswith(".yaml")))


def model_names() -> tuple[str, ...]:
    """Every name of the library: :data:`BUILT_NAMES`, then :func:`file_model_names`."""
    return BUILT_NAMES + file_model_names()
