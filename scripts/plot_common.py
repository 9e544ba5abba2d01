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
