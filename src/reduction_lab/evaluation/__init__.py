"""The paper's evaluation: row evaluation, the run store, metrics, tables and plots."""
