"""Benchmark harness: sweep files, isolated runs, the crash-safe SQLite store, Dask submission.

Pipeline: :func:`~aar_opt.bench.sweep.load_sweep` → :func:`~aar_opt.bench.plan.plan_sweep`
→ :func:`~aar_opt.bench.harness.run_sweep` (each run through
:func:`~aar_opt.bench.launcher.run_forked` locally, :func:`~aar_opt.bench.runner.run_isolated`
on a Dask cluster) → rows in :class:`~aar_opt.bench.store.Store`.
"""
