#!/bin/sh
# The real LIGGGHTS (/usr/bin/liggghts, or $REAL_LIGGGHTS) with one fault
# injected into the batch named $FAULT_BATCH (every batch if unset); other
# batches run untouched.  Used as the config's `liggghts` by
# tests/e2e/test_robust_faults.py.  $FAULT is one of
#   unknown_command  a deck line LIGGGHTS does not know (ERROR, exit 1)
#   error_in_log     a deck line printing an ERROR line (LIGGGHTS exits 0)
#   lost_atoms       sphere 1 starts upwards at 1e4 m/s and leaves the box
#   through_wall     sphere 1 hits the wall at 1e4 m/s, passes it and leaves the box
#   truncate_dump    LIGGGHTS runs fine, then the last dump loses its last line
#   nan_dump         LIGGGHTS runs fine, then a value of the last dump becomes nan
#   empty_dump       LIGGGHTS runs fine, then the last dump is emptied
#   missing_column   LIGGGHTS runs fine, then the last dump's vz column is renamed vy
set -eu
real=${REAL_LIGGGHTS:-/usr/bin/liggghts}
if [ -n "${FAULT_BATCH:-}" ] && [ "$(basename "$PWD")" != "$FAULT_BATCH" ]; then
    exec "$real" "$@"
fi
deck=segment_1.in
case "${FAULT:-}" in
    unknown_command) echo "this_is_not_a_command" >> "$deck" ;;
    error_in_log) echo 'print "ERROR: injected by liggghts_fault.sh"' >> "$deck" ;;
    lost_atoms) sed -i 's/^variable vz0 .*/variable vz0 string 1.0e4/' "$deck" ;;
    through_wall) sed -i 's/^variable vz0 .*/variable vz0 string -1.0e4/' "$deck" ;;
esac
"$real" "$@"
last=$(ls segment_*.dump | sort | tail -n 1)
case "${FAULT:-}" in
    truncate_dump) sed -i '$d' "$last" ;;
    nan_dump) sed -i '$s/ [^ ]* *$/ nan/' "$last" ;;
    empty_dump) : > "$last" ;;
    missing_column) sed -i 's/^ITEM: ATOMS id type z vz/ITEM: ATOMS id type z vy/' "$last" ;;
esac
