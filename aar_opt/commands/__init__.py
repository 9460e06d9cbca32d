"""Subcommands of ``aar-opt``, one module each with ``register(subparsers)`` (imported only
when its command runs; the one-line help each lists is in :data:`aar_opt.cli.COMMANDS`)."""
