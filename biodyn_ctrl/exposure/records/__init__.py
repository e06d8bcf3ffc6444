"""Measured records read from files: tables, instrument files, which column is which axis.

Modules::

    signal_files    CSV (also .gz), Parquet and HDF5 tables; read_signal() picks the reader by suffix
    csv_tables      CSV text to labelled columns of numbers without pandas: header, comments, the bad cell
    recorder_files  WAV (with a calibration) and UFF type 58 records of instruments
    axis_columns    which column of a record is which axis (a_x, x, ax ...), axis maps

The record itself, :class:`~biodyn_ctrl.signals.Signal`, lives at the base. Nothing is
imported here.
"""
