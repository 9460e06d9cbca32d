"""Solvers: one Protocol (:mod:`.base`), one explicit registry (:mod:`.registry`), one module each."""
