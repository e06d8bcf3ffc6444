"""Frequency responses of the network and of any state-space system.

Modules::

    responses     the front door frequency_response (models and systems -> FrequencyResponse) and its routes
    result        FrequencyResponse: complex amplitudes with units, tables, .plot(), .to_control()
    grids         frequency_grid: the one grid builder (linear steps that fit, log points, resolved peaks)
    solve         the batched solve of state-space responses that keeps its digits
    refinement    the default route: modal form certified or refined to every value's 1e-8, solve as fallback
    blocks        how that route splits its frequencies: blocks, and the threads that run them
    realisation   the exactly rescaled realisation it works on: velocity pairs, outputs by structure
    modal_certificate  its modal start, the bound on the start's error, one single-precision correction
    output_start  few dense outputs (the apparent mass) made from their own residues, with their bound
    pole_residue  the modal route: poles, refined residues, one matrix product
    biodynamic    apparent mass, transmissibility, impedance, absorbed power (absolute coordinates)
    tree_route    their route for tree-shaped bodies: elimination from the leaves, with a running error bound
    channels      single channels as transfer functions: zeros, poles, gain, coefficients
    half_power    damping from a sampled response by the half-power bandwidth (eq. 7.1)

Nothing is imported here.
"""
