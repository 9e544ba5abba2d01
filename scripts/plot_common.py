"""What the study plots share: the command line (input CSV, -o PNG, --title) and matplotlib
without a display."""
import argparse
import sys


def parse(doc, input_name):
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument(input_name)
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--title", default="")
    return ap.parse_args()


def pyplot(tool):
    """matplotlib.pyplot on the Agg backend, or None (with a message naming the tool)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except ImportError:
        print("%s: matplotlib is not available" % tool, file=sys.stderr)
        return None


def read_series(source, tool):
    """Rows (dicts keyed by the CSV header) of a run's time series: an impact.csv, or
    SERIES.csv::RUN, the rows of run RUN in a study's series.csv (`study collect`)."""
    import csv
    path, run = source.split("::", 1) if "::" in source else (source, None)
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit("%s: cannot read %s: %s" % (tool, path, e.strerror))
    if run is not None:
        if rows and "run[-]" not in rows[0]:
            sys.exit("%s: %s has no run[-] column (not a study's series.csv)" % (tool, path))
        rows = [r for r in rows if r["run[-]"] == run]
        if not rows:
            sys.exit("%s: %s has no rows of run %s" % (tool, path, run))
    return rows


def finish_grid(fig, axes, used, title, output, dpi):
    """A grid of panels (axes from plt.subplots(..., squeeze=False)): the panels past the first
    `used` blanked, the title set, the figure written."""
    ncol = len(axes[0])
    for k in range(used, len(axes) * ncol):
        axes[k // ncol][k % ncol].axis("off")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(output, dpi=dpi)
