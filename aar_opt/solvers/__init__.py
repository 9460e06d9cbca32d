"""Solvers: one Protocol (:mod:`.base`), one explicit registry (:mod:`.registry`), a module each."""
