"""The report figures' matplotlib (the Agg backend, chosen before pyplot is imported: the report
runs headless) and what every figure ends with: a light grid and a legend on each axis, a tight
layout, the PNG written and the figure closed."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def finish(fig, path, axes=(), dpi=120, legend_size=8, layout_rect=None, **save):
    """A grid and a legend on each of `axes`, the tight layout (within layout_rect), the PNG (savefig's `save`
    options), the figure closed."""
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=legend_size)
    fig.tight_layout(**({"rect": layout_rect} if layout_rect else {}))
    fig.savefig(path, dpi=dpi, **save)
    plt.close(fig)


# What a figure calls a model, kernel or form (its scene name otherwise: tables keep the scene names).
DISPLAY_NAMES = {"csf": "CSF", "stress": "stress tensor", "singularity_free": "singularity-free",
                 "stress_stabilised": "stress tensor S*", "stress_hu_adams": "Hu & Adams stress", "variational": "variational",
                 "cubic": "cubic spline", "quintic": "quintic spline", "wendland_c2": "Wendland C2",
                 "wendland_c4": "Wendland C4", "gaussian": "Gaussian", "morris_corrected": "Morris corrected",
                 "adami2010": "Adami 2010", "fixed_hdx": "fixed h/dx", "fixed_h": "fixed h"}


def display_name(name):
    return DISPLAY_NAMES.get(name, name)
