"""Human-readable sizes, durations and readout values for status fields (GUI-free)."""

from __future__ import annotations


def format_bytes(n: int) -> str:
    """``1.2 MB`` style, decimal units."""
    for unit, div in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= div:
            return f"{n / div:.1f} {unit}"
    return f"{n} B"


def format_duration(seconds: float) -> str:
    """``h:mm:ss`` (or ``m:ss`` under an hour)."""
    s = max(0, int(seconds))
    h, rem = divmod(s, 3600)
    m, s = divmod(rem, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


def format_value(v: float) -> str:
    """A plotted value for a readout: four significant digits, whole counts as such
    (``4096``, ``0.5123``, ``-12.35``, ``1.234e-05``)."""
    if abs(v) >= 1000:
        return f"{v:.0f}"
    return f"{v:.4g}"
