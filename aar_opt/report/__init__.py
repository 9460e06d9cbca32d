"""Reports from a result store: tables, shifted geometric means, performance profiles, plots.

:func:`aar_opt.report.build.write_report` writes the report; the statistics live in
:mod:`.metrics` (formulas) and :mod:`.analysis` (from stored runs to tables).
"""
