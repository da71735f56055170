#!/bin/sh
# NOT LIGGGHTS: a stand-in that prints a line and exits 1 without writing a log,
# only to test the "non-zero exit, no ERROR line" message of mastercurve.io.runner.
echo "fake_liggghts_exit1.sh: giving up"
exit 1
