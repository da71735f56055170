#!/bin/sh
# The real LIGGGHTS (/usr/bin/liggghts, or $REAL_LIGGGHTS), made to fail on one contact of check's
# cohesion table: the deck of contact $FAULT_CONTACT (check.cohesion renders contact k into
# <workdir>/cohesion/k/row_0/run.in) gets a line LIGGGHTS does not know (ERROR, exit 1), both when the
# contacts run together (batch.in in <workdir>/cohesion) and when that contact runs alone.
# Every other run (other contacts, check's normal and tangential batches) is untouched.
# Used by tests/e2e/test_check_cohesion.py.
set -eu
real=${REAL_LIGGGHTS:-/usr/bin/liggghts}
for deck in "${FAULT_CONTACT:-none}/row_0/run.in" run.in; do
    case "$PWD/$deck" in
        */cohesion/"${FAULT_CONTACT:-none}"/row_0/run.in)
            [ -f "$deck" ] && { grep -q this_is_not_a_command "$deck" || echo "this_is_not_a_command" >> "$deck"; } ;;
    esac
done
exec "$real" "$@"
