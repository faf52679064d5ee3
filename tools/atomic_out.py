"""Output files of the plotting and study tools, written under a temporary
name in the same folder and renamed onto the final name once complete, so
that an interrupted tool or a full disk never leaves a truncated CSV or PNG
that looks finished (docs/deck.md section 13)."""
import contextlib
import os


def _temporary(path):
    root, ext = os.path.splitext(path)
    # the extension is kept: matplotlib picks the image format from it
    return f"{root}.tmp{os.getpid()}{ext}"


@contextlib.contextmanager
def atomic_open(path, mode="w", **kw):
    """open(path, mode) whose content appears under path only when the block
    ends without an exception; on failure the temporary file is removed."""
    tmp = _temporary(path)
    try:
        with open(tmp, mode, **kw) as f:
            yield f
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.remove(tmp)
        raise


def save_figure(fig, path, **kw):
    """fig.savefig(path, **kw) through a temporary file and a rename."""
    tmp = _temporary(path)
    try:
        fig.savefig(tmp, **kw)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.remove(tmp)
        raise
