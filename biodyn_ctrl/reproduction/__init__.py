"""The thesis reproduced: its Chapter 4-6 tables and its Chapter 7 report, ours beside its own.

Modules::

    model_tables         Tables 4.4-6.3 (masses, springs, dashpots, matrices) beside the thesis's
    response_tables      Tables 7.1-7.3: natural frequencies, responses to 100 N at feet and hands
    damping_tables       Table 7.4: half-power damping
    whole_body           eq. 7.2, Table 7.5 and the BS 6841 comfort view
    measured_comparison  the models' peaks and damping beside what published studies state
    calibrated_comparison  the calibrated seated and standing bodies over their measured curves
    report               writes all of it, with the figures, into a directory
    index_page           the report's index.md
    markdown             tables as GitHub-flavoured Markdown

Nothing is imported here.
"""
