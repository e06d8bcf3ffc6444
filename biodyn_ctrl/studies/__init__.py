"""Studies of bodies: fits to measured data, the calibrated bodies, published models, populations.

Modules::

    least_squares   the core every fit shares: parameter scaling, the bounded solve, standard errors
    fitting         fit(): a model's parameters fitted to a measured response -> FitResult
    joint_fit       fit_targets(): one model fitted to several measured curves at once -> JointFitResult
    published_data  published measurements (curves, summary numbers, transfer functions) with their sources
    calibration_targets  the measured curves of the calibrations (ISO 5982, Fairley & Griffin) and misfits
    seated_calibration   the calibrated seated body: its joint fit and its data file
    calibration     calibrated_model(posture=...): the calibrated bodies, read from data; the standing fit
    model_names     the names of the model library and which a subject builds (no NumPy: --help lists them)
    library         published lumped models of others, as model files with their sources
    populations     population(): many subjects at once, in process or on Dask -> one table
    population_bodies  the body a population builds for each subject: a library name or a callable

Nothing is imported here.
"""
