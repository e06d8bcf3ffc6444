"""Outputs made from their own residues: few dense outputs of the refined route's modal start (issue 19).

When every output is a dense row on the positions (``C_v = 0``, no ``s`` term in ``D``) and there are
fewer outputs than states -- the apparent mass ``F_base = Σ m_i a_i + m_0`` -- the start's outputs are
``y = (C_u res) φ + D0``: one small product instead of the states' and then ``C_u u``, and its bound is
one small product of fixed coefficients on the certificate's basis
(:meth:`~biodyn_ctrl.dynamics.frequency_domain.modal_certificate.ModalStart.output_start`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from biodyn_ctrl.dynamics.frequency_domain.realisation import EPS, Realisation, single_precision

__all__ = ["OutputStart"]


@dataclass
class OutputStart:
    """Outputs made from their own residues: ``y = (C_u res) φ + D0`` and its certificate (fixed coefficients).

    For every output a dense row on the positions (``C_v = 0``, no ``s`` term in ``D``) and fewer outputs
    than states, e.g. the apparent mass ``F_base = Σ m_i a_i + m_0``. The bound on ``|y − y*|``:

    * ``|C_u| |e_u|`` with ``|e_u|`` the state certificate (its rows are linear in the basis, so
      ``|C_u| cert`` is the output's), plus ``Σ_i |C_pi|`` times the normwise ``ρ`` term;
    * the rounding of the output residues ``C_u res`` (``γ_{|U|+2} |C_u||res|``) and of their sum, on the
      same terms as the state's own rounding: ``(1 + 2 (|U| + 2)/(terms + 8))`` times its ``|C_u|`` image
      (that rounding part bounds ``(terms/2 + 5) ε Σ |res||φ|`` of the folded residues).
    """

    rows: int
    res: np.ndarray  # (p m, terms)
    d0: np.ndarray  # (p m,)
    weight: np.ndarray  # Σ_i |C_pi| per (p, j)
    cert_scale: np.ndarray
    cert32: np.ndarray
    cert_inflate: float

    @classmethod
    def of(cls, real: Realisation, start: np.ndarray, cert: np.ndarray, rounding: np.ndarray, gamma_s: float):
        """The output start of ``real``, or ``None`` where the outputs do not qualify (or are no fewer than states)."""
        plan = real.outputs
        nU, m = real.U.size, plan.m
        qualifies = (
            plan.mono_rows.size == 0
            and np.array_equal(plan.dense_rows, np.arange(plan.p))
            and plan.p < nU
            and not np.any(plan.Cv)
            and (plan.dense_d1 is None or not np.any(plan.dense_d1))
        )
        if not qualifies:
            return None
        cu = plan.Cu
        terms = start.shape[0]
        res = np.einsum("pi,tij->pjt", cu, start).reshape(plan.p * m, terms)
        abs_cu = np.abs(cu)
        width = cert.shape[1]
        extra = 1.0 + 2 * (nU + 2) * EPS / gamma_s  # the rounding part bounds (terms/2 + 5) ε Σ |res||φ| (folded)
        out_cert = np.einsum("pi,ijc->pjc", abs_cu, cert.reshape(nU, m, width))
        out_cert += (extra - 1.0) * np.einsum("pi,ijc->pjc", abs_cu, rounding.reshape(nU, m, width))
        out_cert = out_cert.reshape(plan.p * m, width) * (1.0 + (nU + 4) * EPS)  # the sums' own rounding
        scale, cert32, inflate = single_precision(out_cert)
        weight = np.repeat(abs_cu.sum(axis=1), m) * (1.0 + nU * EPS)
        return cls(plan.p * m, res, plan.dense_d0.reshape(-1).astype(float), weight, scale, cert32, inflate)
