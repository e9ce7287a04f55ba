"""Executable theory: one module per claim of the paper, a registry and a runner.

See :mod:`reduction_lab.theory.claims` for the list of claims and
:mod:`reduction_lab.theory.battery` for running them (``reduction-lab verify``).
"""
