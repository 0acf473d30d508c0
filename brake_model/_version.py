"""The package's version (pyproject.toml's), in a module of its own: what records it imports nothing else."""
__version__ = "0.7.0"
