"""File formats and output: the C-space map archive (arrays + JSON manifest, no pickle), and
:mod:`tango_planner.io.atomic`, the one writer of every file and figure (temporary file beside
the target, fsync, rename)."""

from tango_planner.io.mapfile import FORMAT_NAME, FORMAT_VERSION, read_archive, write_archive

__all__ = ["FORMAT_NAME", "FORMAT_VERSION", "read_archive", "write_archive"]
