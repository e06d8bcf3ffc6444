"""Many subjects at once: their measurements as arrays, where they come from, their bodies as stacks.

Modules::

    subject_batches  SubjectBatch: many subjects' 31 measurements and body masses as arrays; tables with units
    distributions    where a population's subjects come from: ANSUR II spreads, LogNormal, Uniform
    standing_stacks  the standing body of many subjects at once: stacks of M, K, C
    seated_stacks    the seated body of many subjects at once: stacks of M, K, C

The same segment formulas serve one subject and many (:mod:`biodyn_ctrl.body.segments`).
Nothing is imported here.
"""
