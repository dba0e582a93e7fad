"""One colour per estimator across every plot of the project (plot_results.py, plot_tradeoff.py,
animate.py): the bundled estimators' labels have fixed colours; any other label gets one of the
remaining colours, chosen by a stable hash of the label (the same in every plot and run)."""
import zlib

import matplotlib

_TAB = matplotlib.colormaps["tab10"].colors
FIXED = {
    "cog": _TAB[7],                # grey: the static baseline
    "zmp": _TAB[0],                # blue
    "sczmp": _TAB[3],              # red: the paper's estimator
    "kalman_zmp": _TAB[2],         # green: ours
    "kalman_zmp_imu": _TAB[1],     # orange
    "kalman_zmp_rocking": _TAB[4], # purple
}
_REST = [c for c in matplotlib.colormaps["tab20"].colors if c not in FIXED.values()]
TRUTH = "black"


def colour(label):
    """The colour of an estimator label."""
    if label in FIXED:
        return FIXED[label]
    return _REST[zlib.crc32(label.encode()) % len(_REST)]
