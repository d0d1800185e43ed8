"""matplotlib for the benchmarks' plots, off screen (Agg): a figure of panels, and one way to
dress a panel."""


def Figure(panels, size, **kwargs):
    """(pyplot, figure, the list of its axes): panels side by side, figsize = size."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, panels, figsize=size, squeeze=False, **kwargs)
    return plt, fig, list(axes[0])


def Dress(ax, xlabel, ylabel, title, ylog=True, legend=7, loc="best", titlesize=None):
    """Log x (and log y unless ylog is False), labels, title, a light grid and the legend."""
    ax.set_xscale("log")
    if ylog:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=titlesize)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=legend, loc=loc)


def Save(fig, path, title, dpi=100):
    """The figure's title, a tight layout, written to path."""
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
