"""The one colour, label and style map of telos's plots (tools/plot_results.py and the study
report's figures), the standard-error helper both use, significance stars, and the output
options --format / --dpi. Import it from a script in tools/ (`import telos_plot_style`).

Same input => same bytes: every writer is told not to stamp dates or software versions.
"""
import math
import os

ESTIMATORS = ["amnesic", "memory", "rbii-1", "rbii-2"]
PROBABILISTIC = ["memory", "rbii-1", "rbii-2"]

# One colour per estimator or assistance mode, in every plot (matplotlib's tab10 colours).
COLORS = {"amnesic": "#7f7f7f", "memory": "#ff7f0e", "rbii-1": "#1f77b4", "rbii-2": "#2ca02c",
          "teleop": "#4d4d4d", "none": "#4d4d4d"}
# Estimators beyond the paper's four (a database may hold more): colours in a fixed order.
EXTRA_COLORS = ["#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf", "#d62728"]
LABELS = {"amnesic": "Amnesic", "memory": "Memory", "rbii-1": "RBII-1", "rbii-2": "RBII-2",
          "teleop": "Teleop", "none": "Teleop"}
MARKERS = {"amnesic": "s", "memory": "D", "rbii-1": "^", "rbii-2": "o"}
INTERFACE_TITLES = {"joystick": "3-axis joystick", "sip-n-puff": "Sip-N-Puff"}

FORMATS = ["png", "pdf", "svg"]
DEFAULT_FORMAT = "png"
DEFAULT_DPI = 200


def color(name, known=()):
    """The colour of estimator or assistance mode `name`; an estimator outside the map takes
    the next of EXTRA_COLORS by its position in `known` (a list of the extra names)."""
    if name in COLORS:
        return COLORS[name]
    extra = [k for k in known if k not in COLORS]
    index = extra.index(name) if name in extra else len(extra)
    return EXTRA_COLORS[index % len(EXTRA_COLORS)]


def label(name):
    return LABELS.get(name, name)


def interface_title(interface):
    """A panel's name for `interface` ("3-axis joystick"); None (a database whose interface is
    not a swept axis, without its scenario) says that it is not recorded."""
    if interface is None:
        return "interface not recorded"
    return INTERFACE_TITLES.get(interface, interface)


def mean_se(values):
    """Mean and standard error (s.d. with n - 1 over sqrt(n)) of the finite values. No value:
    (nan, nan); one value: (value, nan) -- a standard error of one value is not defined."""
    v = [float(x) for x in values if x is not None and math.isfinite(float(x))]
    if not v:
        return math.nan, math.nan
    m = sum(v) / len(v)
    if len(v) < 2:
        return m, math.nan
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
    return m, sd / math.sqrt(len(v))


def error_bars(ses):
    """Error-bar lengths for matplotlib: an undefined standard error (nan) draws no bar."""
    return [0.0 if s is None or not math.isfinite(s) else s for s in ses]


def format_se(se, digits=3):
    """A standard error as text: "n/a" when undefined (n < 2)."""
    if se is None or not math.isfinite(se):
        return "n/a"
    return f"{se:.{digits}g}"


def stars(p):
    """Significance stars of a p-value: *** < 0.001, ** < 0.01, * < 0.05, "n.s." otherwise,
    "" when there is no test (nan)."""
    if p is None or not math.isfinite(p):
        return ""
    if p < 0.001:
        return "***"
    if p < 0.01:
        return "**"
    if p < 0.05:
        return "*"
    return "n.s."


def dodge(index, count, width=0.8):
    """The x offset of series `index` of `count` side by side within a slot of `width`."""
    step = width / count
    return (index - (count - 1) / 2) * step


def text_color(rgba):
    """Dark text on light cells, white on dark (relative luminance of the cell's colour)."""
    r, g, b = rgba[0], rgba[1], rgba[2]
    lin = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in (r, g, b)]
    luminance = 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]
    return "black" if luminance > 0.3 else "white"


def add_output_arguments(parser):
    """--format png|pdf|svg (default png) and --dpi (default 200)."""
    parser.add_argument("--format", choices=FORMATS, default=DEFAULT_FORMAT,
                        help=f"figure file format (default {DEFAULT_FORMAT})")
    parser.add_argument("--dpi", type=positive_dpi, default=DEFAULT_DPI,
                        help=f"resolution of raster output, dots per inch (default {DEFAULT_DPI})")


def positive_dpi(text):
    import argparse
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of dots per inch, got '{text}'")
    if not 10 <= v <= 2400:
        raise argparse.ArgumentTypeError(f"expected a dpi in [10, 2400], got {v}")
    return v


def configure(plt):
    """The shared rc settings: fonts, SVG text kept as text (editable, searchable), and a fixed
    SVG id salt for reproducible files."""
    plt.rcParams.update({"font.size": 8, "svg.hashsalt": "telos", "svg.fonttype": "none",
                         "pdf.compression": 6})


def save_figure(plt, fig, out_dir, stem, fmt=DEFAULT_FORMAT, dpi=DEFAULT_DPI):
    """Writes `fig` as OUT_DIR/STEM.FMT at `dpi` without dates or versions in the file, closes
    it and returns the file's name."""
    name = f"{stem}.{fmt}"
    metadata = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None},
                "pdf": {"CreationDate": None, "ModDate": None, "Producer": None,
                        "Creator": None}}[fmt]
    fig.savefig(os.path.join(out_dir, name), dpi=dpi, format=fmt, metadata=metadata)
    plt.close(fig)
    return name
