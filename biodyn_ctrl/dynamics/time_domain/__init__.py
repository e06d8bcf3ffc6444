"""Time responses: exact discretisation, the modal recursion, records of any length.

Modules::

    simulation  simulate(): the response to a sampled record by exact (ZOH) discretisation
    recursion   the discrete recursion block by block: modal filters, Schur fallback
    residualisation  modes ringing above fs/2 replaced by their static gain; minimum_sample_rate()
    streaming   simulate_blocks(), write_response(): blocks in, blocks out (Parquet/CSV, metrics)

Nothing is imported here.
"""
