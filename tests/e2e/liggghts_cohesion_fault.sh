#!/bin/sh
# The real LIGGGHTS (/usr/bin/liggghts, or $REAL_LIGGGHTS), made to fail on one contact of check's
# cohesion table: in the run directory of contact $FAULT_CONTACT (check.cohesion runs contact k in
# <workdir>/cohesion/k/row_0) a line LIGGGHTS does not know is appended to the deck (ERROR, exit 1).
# Every other run (other contacts, check's normal and tangential batches) is untouched.
# Used by tests/e2e/test_check_cohesion.py.
set -eu
real=${REAL_LIGGGHTS:-/usr/bin/liggghts}
case "$PWD" in
    */cohesion/"${FAULT_CONTACT:-none}"/row_0) echo "this_is_not_a_command" >> run.in ;;
esac
exec "$real" "$@"
