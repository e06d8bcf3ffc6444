"""The network as python-control systems, and what is computed from them.

Modules and folders::

    systems           to_statespace(force | base): the one place second order -> state space; as_system
    excitation        infer_excitation: the one rule of excitation=None (given, else from the inputs, else base)
    eigenbasis        diagonal (modal) coordinates with biorthogonal left/right eigenvectors
    frequency_domain/ frequency responses: the front door, the routes, named responses, channels
    modes/            undamped and damped modes, modal mass, stacks of many models
    time_domain/      time responses by exact discretisation, streaming of long records
    files/            transfer functions and measured responses to and from files

A module that takes a network or a python-control system calls
:func:`biodyn_ctrl.dynamics.systems.as_system` (the one model contract); one that takes a network
only, :func:`biodyn_ctrl.body.elements.check_model`. Nothing is imported here.
"""
