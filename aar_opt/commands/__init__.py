"""Subcommands of ``aar-opt``, one module each with ``register(subparsers)``."""
