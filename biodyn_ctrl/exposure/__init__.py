"""Vibration as the standards judge it; nothing here knows about the body model.

Modules::

    records/        measured records from files (CSV, Parquet, HDF5, WAV, UFF); which column is which axis
    standard_data   the published values of the standards, read from the package's data files
    weightings      the ISO 8041-1 frequency weightings as systems and digital filters
    metrics         a_w, running r.m.s., MTVV, VDV, MSDV, crest factor: evaluate()
    scaled_sums     sums of fourth powers without overflow; the overflow check of a record
    bands           one-third-octave bands and the band method of weighted r.m.s.
    spectra         a stated acceleration PSD: its check, and a record of it (record_from_psd)
    accumulation    the metrics of a record that arrives block by block
    criteria        A(8), Directive 2002/44/EC, ISO 2631-1 Annex C, BS 6841, ISO 5349-1
    health          ISO 2631-1 Annex B: caution zones, the two routes, which one applies
    directive       the Directive 2002/44/EC values of several axes: A(8) and VDV per axis
    axes            several axes of one record: Table 1 weightings and k, a_v: evaluate_axes()
    daily           a working day of several tasks: A(8), daily VDV: daily_exposure()
    assessment      the metrics and verdicts of one channel together
    comfort         the BS 6841 action-level curves (thesis Fig. 2.3)

The sampled record itself, :class:`~biodyn_ctrl.signals.Signal`, lives at the base
(:mod:`biodyn_ctrl.signals`). Nothing is imported here.
"""
