"""The report figures' matplotlib (the Agg backend, chosen before pyplot is imported: the report
runs headless) and what every figure ends with: a light grid and a legend on each axis, a tight
layout, the PNG written and the figure closed."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def finish(fig, path, axes=(), dpi=120, legend_size=8):
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=legend_size)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
