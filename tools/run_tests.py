"""Run pytest and exit without interpreter teardown.

OMPL's nanobind bindings print "leaked instances/functions" warnings at interpreter shutdown
(harmless: the bindings report objects still alive when the interpreter exits). Exiting with
os._exit after pytest has printed its summary keeps pytest's closing line the last line of the
output. pytest's exit code 5 (no tests collected) is passed through, so an empty suite fails. The
``__main__`` guard matters: worker processes started with "spawn" (a Dask LocalCluster) import
this module again.
"""

import os
import sys

import pytest

if __name__ == "__main__":
    code = int(pytest.main(sys.argv[1:]))
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
