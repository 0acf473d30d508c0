"""Plot helpers shared by the figure scripts (Agg backend, one look for every figure)."""
from __future__ import annotations

from pathlib import Path


def figure(figsize=(7, 4.5)):
    """A new (fig, ax) on the non-interactive Agg backend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt.subplots(figsize=figsize)


def finish(fig, ax, path, xlabel: str, ylabel: str, title: str, legend_fontsize: float | None = 8,
           legend_loc: str = "best", dpi: int = 120) -> Path:
    """Label, grid, legend, save to ``path`` and close; returns the path."""
    import matplotlib.pyplot as plt
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    if legend_fontsize is not None:
        ax.legend(fontsize=legend_fontsize, loc=legend_loc)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return Path(path)
