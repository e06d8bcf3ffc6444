"""Stacks of standing models equal the models built one by one; the mirror split block-diagonalises them."""

import numpy as np
import pytest

from biodyn_ctrl import Subject, standing_model
from biodyn_ctrl.body.segments import SegmentParameters
from biodyn_ctrl.body.stacks.standing_stacks import checked_mirror_bases, standing_stack
from biodyn_ctrl.body.stacks.subject_batches import SubjectBatch
from biodyn_ctrl.body.standing import DOFS

PRESET = Subject.us_male_50th()
SUBJECTS = [
    PRESET,
    PRESET.scaled(stature=1.80, body_mass=82.0),
    PRESET.replace(calf_circumference=0.36, body_mass=72.0),
]


@pytest.mark.parametrize("rule", ["series", "table_4_5"])
def test_stack_equals_models_built_one_by_one(rule):
    viscosity = np.array([0.003, 0.004, 0.002])
    stack = standing_stack(SubjectBatch.from_subjects(SUBJECTS), SegmentParameters(viscosity=viscosity), rule)
    assert stack.dofs == DOFS and len(stack) == 3
    for row, subject in enumerate(SUBJECTS):
        model = standing_model(subject, stiffness_rule=rule, viscosity=float(viscosity[row]))
        np.testing.assert_allclose(np.diag(model.M), stack.masses[row], rtol=1e-14)
        np.testing.assert_allclose(stack.K[row], model.K, rtol=1e-13, atol=1e-9)
        np.testing.assert_allclose(stack.C[row], model.C, rtol=1e-13, atol=1e-12)


def test_mirror_bases_split_the_standing_body():
    sym, anti = checked_mirror_bases(DOFS)
    assert sym.shape == (15, 10) and anti.shape == (15, 5)
    full = np.hstack([sym, anti])
    np.testing.assert_allclose(full.T @ full, np.eye(15), atol=1e-15)
    model = standing_model()
    root = np.sqrt(np.diag(model.M))
    kt = model.K / np.outer(root, root)
    assert np.abs(sym.T @ kt @ anti).max() < 1e-9 * np.abs(kt).max()  # no coupling between the halves
    assert np.abs(anti.T @ root).max() < 1e-12  # the platform drives no antisymmetric motion
